// The table between an enum's codes and the names files and the CLI write for them: one lookup
// each way, shared by the reason codes (reason.cpp) and the bad-input kinds (status.cpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace ringcal {

template <typename Code>
struct CodeName {
  Code code;
  const char* name;
};

// The code's name; `fallback` for a code the table does not hold.
template <typename Code, size_t N>
const char* NameOfCode(const CodeName<Code> (&table)[N], Code code, const char* fallback) {
  for (const CodeName<Code>& n : table)
    if (n.code == code) return n.name;
  return fallback;
}

// The code of a name; none for a name the table does not hold.
template <typename Code, size_t N>
std::optional<Code> CodeOfName(const CodeName<Code> (&table)[N], const std::string& name) {
  for (const CodeName<Code>& n : table)
    if (name == n.name) return n.code;
  return std::nullopt;
}

}  // namespace ringcal
