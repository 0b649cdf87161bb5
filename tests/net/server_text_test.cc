#include "net/server_text.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace lagea::net {
namespace {

const std::string kFffd = "\xEF\xBF\xBD";

TEST(Printable, InvalidUtf8BecomesReplacementCharacters) {
  EXPECT_EQ(printable("ok \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"),
            "ok \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");  // 2-, 3- and 4-byte characters kept
  EXPECT_EQ(printable("a\xFF"
                      "b"),
            "a" + kFffd + "b");
  EXPECT_EQ(printable("\xC3"), kFffd);                           // truncated sequence
  EXPECT_EQ(printable("\xC0\xAF"), kFffd + kFffd);               // overlong '/'
  EXPECT_EQ(printable("\xED\xA0\x80"), kFffd + kFffd + kFffd);   // a UTF-16 surrogate
  EXPECT_EQ(printable("\xF4\x90\x80\x80").substr(0, 3), kFffd);  // above U+10FFFF
  // what the JSON writer of feedback.jsonl accepts
  EXPECT_NO_THROW(nlohmann::json(printable("\x80\xBF\xFE\xC3(")).dump());
}

TEST(Printable, OneLineAndCutAtACharacterBoundary) {
  EXPECT_EQ(printable("line\r\nnext\ttab\x01"), "line  next tab ");
  EXPECT_EQ(printable("abcdef", 4), "abcd...");
  EXPECT_EQ(printable("ab\xC3\xA9", 3), "ab...");  // never half of the 2-byte character
  EXPECT_EQ(printable("abc", 3), "abc");
}

TEST(Redact, EveryOccurrenceOfTheSecret) {
  EXPECT_EQ(redact("Incorrect API key provided: sk-123. Key sk-123!", "sk-123"),
            "Incorrect API key provided: [redacted]. Key [redacted]!");
  EXPECT_EQ(redact("no key here", ""), "no key here");
  EXPECT_EQ(redact("aaaa", "aa"), "[redacted][redacted]");
}

}  // namespace
}  // namespace lagea::net
