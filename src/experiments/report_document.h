// A report as a list of blocks (headings, paragraphs, tables, figures), written out twice from
// the same blocks: as Markdown beside its figure files, and as one self-contained HTML page with
// the figures embedded as base64 PNG.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace lagea::experiments {

struct Heading {
  int level = 2;  // 1 = the title
  std::string text;
};
// Plain text; `code` spans are the only markup, written as <code> in HTML.
struct Paragraph {
  std::string text;
};
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // (rows x header.size())
};
struct Figure {
  std::filesystem::path png;  // an existing file; the Markdown links to it relative to its dir
  std::string caption;
};
using Block = std::variant<Heading, Paragraph, Table, Figure>;

struct Document {
  std::vector<Block> blocks;
};

// `table` as a Markdown table: "| a | b |", "|---|---|", a line per row.
std::string markdown_table(const Table& table);
// The document as Markdown, figures linked relative to `dir` (where the Markdown goes).
std::string to_markdown(const Document& doc, const std::filesystem::path& dir);
// The document as one HTML page; throws lagea::Error for a figure file that cannot be read.
std::string to_html(const Document& doc);

}  // namespace lagea::experiments
