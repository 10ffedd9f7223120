#include "common/text_limits.h"

namespace ringcal {

size_t BracketNesting(const std::string& text) {
  size_t depth = 0, deepest = 0;
  char quote = 0;
  bool comment = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (comment) {
      comment = c != '\n';
      continue;
    }
    if (quote) {
      if (quote == '"' && c == '\\') {
        ++i;  // the escaped character
      } else if (c == quote) {
        if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'')
          ++i;  // '' inside '...'
        else
          quote = 0;
      }
      continue;
    }
    // A quote opens a string only where a value can start (an apostrophe inside a word, as in
    // a YAML plain scalar, does not: skipping the rest of the file as a string would miss what
    // it nests).
    const char before = i == 0 ? '\n' : text[i - 1];
    const bool value_start = before == ' ' || before == '\t' || before == '\n' || before == '\r' ||
                             before == '[' || before == '{' || before == ',' || before == ':';
    if ((c == '"' || c == '\'') && value_start) {
      quote = c;
    } else if (c == '#' &&
               (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\n' || text[i - 1] == '\t')) {
      comment = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

std::string CheckTextNesting(const std::string& text) {
  const size_t nesting = BracketNesting(text);
  if (nesting <= kMaxTextNesting) return "";
  return "nested " + std::to_string(nesting) + " levels deep (at most " +
         std::to_string(kMaxTextNesting) + " are read)";
}

std::string ShownText(const std::string& text) {
  std::string shown;
  for (char c : text.substr(0, kShownTextChars)) shown += c >= 32 && c < 127 ? c : '?';
  return text.size() > kShownTextChars ? shown + "..." : shown;
}

}  // namespace ringcal
