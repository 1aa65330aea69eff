#include "tokens.h"

#include <cmath>
#include <cstdio>

namespace holes3d::io {

namespace {

bool is_blank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

} // namespace

void split(std::string_view line, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i]))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]))
      ++i;
    if (i > start)
      tokens.push_back(line.substr(start, i - start));
  }
}

std::string quoted(std::string_view token)
{
  constexpr std::size_t limit = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned int>(c));
      out += escaped;
    }
  }
  if (token.size() > limit)
    out += "...";
  return out + "'";
}

std::string number_problem(std::string_view token)
{
  double value = 0;
  if (!parse_number(token, value))
    return quoted(token) + ", not a number";
  return std::isnan(value) ? std::string("NaN") : std::string("infinite");
}

} // namespace holes3d::io
