// Limits on the structure of the text files ringcal parses (YAML, JSON), checked before a
// parser sees them: parsers and the walks over their trees recurse once per level, so a file of
// a few hundred kilobytes nested 200,000 deep overflows the stack.
#pragma once

#include <cstddef>
#include <string>

namespace ringcal {

// Characters of a file's text a message quotes back (a pose id, a frame name, a header word):
// enough to recognise it, never a whole hostile line.
constexpr size_t kShownTextChars = 40;

// `text` as a message quotes it: its first kShownTextChars characters, any byte outside
// printable ASCII shown as '?', and "..." when it was cut.
std::string ShownText(const std::string& text);

// Levels of brackets ([ and {) a YAML or JSON file may nest: ringcal's own files nest four.
constexpr size_t kMaxTextNesting = 64;

// The deepest nesting of [ and { outside quoted strings ("..." with backslash escapes, '...'
// with doubled quotes; a quote opens one only where a value can start) and comments (# to the
// end of the line, after a space or at a line's start). Conservative: a bracket inside a YAML
// plain scalar counts too.
size_t BracketNesting(const std::string& text);

// "" when the text nests no deeper than kMaxTextNesting, else the reason for an error message.
std::string CheckTextNesting(const std::string& text);

}  // namespace ringcal
