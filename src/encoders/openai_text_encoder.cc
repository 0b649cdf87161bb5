// `openai:URL[#model]`: POST {"model", "input": [...], "encoding_format": "float"} to an
// OpenAI-compatible embeddings endpoint, `batch` inputs per request, and read data[i].embedding
// back in data[i].index order. Transport (timeouts, retries, API key) is net::HttpJsonClient's.
#include "core/error.h"
#include "encoders/text_encoder.h"

namespace lagea::encoders {
namespace {

// OpenAI-style bases end in /v1 (as SDK base URLs do); a bare server root gets /v1 added.
std::string endpoint_path(const std::string& url) {
  return url.ends_with("/v1") || url.ends_with("/v1/") ? "/embeddings" : "/v1/embeddings";
}

std::string trim_slash(std::string url) {
  if (url.ends_with('/')) url.pop_back();
  return url;
}

class OpenAiTextEncoder final : public TextEncoder {
 public:
  OpenAiTextEncoder(const std::string& url, const std::string& model,
                    const OpenAiEmbeddingsConfig& config)
      : TextEncoder("openai:" + url + (model.empty() ? "" : "#" + model), 0),
        client_(trim_slash(url), config.http),
        path_(endpoint_path(url)),
        model_(model),
        batch_(config.batch) {
    if (batch_ < 1) fail("openai embeddings batch {} is invalid (expected >= 1)", batch_);
    // learn the dimension now: an unreachable or misconfigured server fails at start
    auto probe = request({"dimension probe"}, 0);
    set_dim(static_cast<int>(probe.front().size()));
    if (dim() < 1) fail("embeddings server {} returned an empty vector", client_.base_url());
  }

  Embeddings embed(std::span<const std::string> texts) override {
    Embeddings out(static_cast<int>(texts.size()), dim());
    for (size_t start = 0; start < texts.size(); start += batch_) {
      const size_t count = std::min(texts.size() - start, static_cast<size_t>(batch_));
      auto vectors = request({texts.begin() + start, texts.begin() + start + count}, dim());
      for (size_t i = 0; i < count; ++i) {
        std::copy(vectors[i].begin(), vectors[i].end(),
                  out.row(static_cast<int>(start + i)).begin());
      }
    }
    return out;
  }

 private:
  // One request; `expected_dim` 0 accepts any (consistent) length.
  std::vector<std::vector<float>> request(const std::vector<std::string>& inputs,
                                          int expected_dim) const {
    nlohmann::json body = {{"input", inputs}, {"encoding_format", "float"}};
    if (!model_.empty()) body["model"] = model_;
    const nlohmann::json reply = client_.post_json_or_fail(path_, body);
    try {
      return parse(reply, inputs.size(), expected_dim);
    } catch (const nlohmann::json::exception& e) {
      fail("embeddings reply from {}{} is malformed: {}", client_.base_url(), path_, e.what());
    }
  }

  std::vector<std::vector<float>> parse(const nlohmann::json& reply, size_t count,
                                        int expected_dim) const {
    const auto where = client_.base_url() + path_;
    if (!reply.contains("data") || !reply["data"].is_array() || reply["data"].size() != count) {
      fail("embeddings reply from {} has no data array of {} entries: {}", where, count,
           reply.dump().substr(0, 200));
    }
    std::vector<std::vector<float>> out(count);
    size_t want = static_cast<size_t>(expected_dim);  // 0: the first entry sets it
    for (size_t i = 0; i < count; ++i) {
      const auto& item = reply["data"][i];
      const bool has_vector =
          item.is_object() && item.contains("embedding") && item["embedding"].is_array();
      // servers that omit "index" answer in input order
      const size_t index = has_vector ? item.value("index", i) : count;
      if (index >= count || !out[index].empty()) {
        fail("embeddings reply from {}: entry {} has a bad index or no embedding array", where, i);
      }
      for (const auto& v : item["embedding"]) {
        if (!v.is_number()) fail("embeddings reply from {}: entry {} holds a non-number", where, i);
        out[index].push_back(v.get<float>());
      }
      if (want == 0) want = out[index].size();
      if (out[index].size() != want || want == 0) {
        fail("embeddings reply from {}: entry {} has {} values, expected {}", where, i,
             out[index].size(), want);
      }
    }
    return out;
  }

  net::HttpJsonClient client_;
  std::string path_;
  std::string model_;
  int batch_;
};

}  // namespace

std::unique_ptr<TextEncoder> make_openai_text_encoder(const std::string& url,
                                                      const std::string& model,
                                                      const OpenAiEmbeddingsConfig& config) {
  return std::make_unique<OpenAiTextEncoder>(url, model, config);
}

}  // namespace lagea::encoders
