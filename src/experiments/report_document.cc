#include "experiments/report_document.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/files.h"
#include "experiments/run_dir.h"
#include "net/base64.h"

namespace lagea::experiments {
namespace {

namespace fs = std::filesystem;

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Escaped text with `code` spans as <code>.
std::string inline_html(const std::string& text) {
  std::string out;
  bool in_code = false;
  size_t start = 0;
  for (size_t tick = text.find('`'); tick != std::string::npos; tick = text.find('`', start)) {
    out += escape_html(text.substr(start, tick - start)) + (in_code ? "</code>" : "<code>");
    in_code = !in_code;
    start = tick + 1;
  }
  out += escape_html(text.substr(start));
  return in_code ? out + "</code>" : out;
}

struct MarkdownWriter {
  const fs::path& dir;
  std::string operator()(const Heading& h) const {
    return std::string(h.level, '#') + " " + h.text + "\n\n";
  }
  std::string operator()(const Paragraph& p) const { return p.text + "\n\n"; }
  std::string operator()(const Table& t) const { return markdown_table(t) + "\n"; }
  std::string operator()(const Figure& f) const {
    return fmt::format("![{}]({})\n\n{}\n\n", f.caption, fs::relative(f.png, dir).string(),
                       f.caption);
  }
};

struct HtmlWriter {
  std::string operator()(const Heading& h) const {
    return fmt::format("<h{0}>{1}</h{0}>\n", h.level, inline_html(h.text));
  }
  std::string operator()(const Paragraph& p) const {
    return "<p>" + inline_html(p.text) + "</p>\n";
  }
  std::string operator()(const Table& t) const {
    std::string out = "<table>\n<tr>";
    for (const auto& h : t.header) out += "<th>" + inline_html(h) + "</th>";
    out += "</tr>\n";
    for (const auto& row : t.rows) {
      out += "<tr>";
      for (const auto& c : row) out += "<td>" + inline_html(c) + "</td>";
      out += "</tr>\n";
    }
    return out + "</table>\n";
  }
  std::string operator()(const Figure& f) const {
    std::string png = read_file(f.png);
    std::string data =
        net::base64_encode({reinterpret_cast<const uint8_t*>(png.data()), png.size()});
    return fmt::format(
        "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}"
        "</figcaption></figure>\n",
        inline_html(f.caption), data);
  }
};

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:1em 0}th,td{border:1px solid #bbb;padding:3px 8px;"
    "text-align:left}th{background:#eee}"
    "img{max-width:100%}figcaption{font-size:90%;color:#555}code{background:#f3f3f3}";

std::string title_of(const Document& doc) {
  for (const auto& b : doc.blocks) {
    if (const auto* h = std::get_if<Heading>(&b); h && h->level == 1) return h->text;
  }
  return "lagea report";
}

}  // namespace

std::string markdown_table(const Table& t) {
  std::string md = fmt::format("| {} |\n|", fmt::join(t.header, " | "));
  for (size_t i = 0; i < t.header.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& row : t.rows) md += fmt::format("| {} |\n", fmt::join(row, " | "));
  return md;
}

std::string to_markdown(const Document& doc, const fs::path& dir) {
  std::string md;
  for (const auto& b : doc.blocks) md += std::visit(MarkdownWriter{dir}, b);
  return md;
}

std::string to_html(const Document& doc) {
  std::string body;
  for (const auto& b : doc.blocks) body += std::visit(HtmlWriter{}, b);
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>"
      "<style>{}</style></head>\n<body>\n{}</body></html>\n",
      escape_html(title_of(doc)), kStyle, body);
}

}  // namespace lagea::experiments
