// Whitespace-separated tokens of a text line and the numbers they hold.
#ifndef HOLES3D_IO_TOKENS_H
#define HOLES3D_IO_TOKENS_H

#include <charconv>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace holes3d::io {

/// The tokens of `line` separated by blanks (space, tab, CR, LF, VT, FF), into `tokens`.
void split(std::string_view line, std::vector<std::string_view>& tokens);

/// A token as it appears in a message, in single quotes: printable ASCII kept, other bytes as
/// \xNN, long ones cut, so that binary garbage cannot wreck the terminal.
std::string quoted(std::string_view token);

/// A number filling the whole token, with an optional leading '+': a decimal floating-point
/// number for double (from_chars also accepts nan and inf, which the callers reject by name),
/// a decimal integer otherwise.
template <class Number>
bool parse_number(std::string_view token, Number& value)
{
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  const char* last = token.data() + token.size();
  const auto [end, error] = std::from_chars(token.data(), last, value);
  return error == std::errc() && end == last;
}

/// Why a token is no finite double: "'abc', not a number", "NaN" or "infinite".
std::string number_problem(std::string_view token);

} // namespace holes3d::io

#endif // HOLES3D_IO_TOKENS_H
