#pragma once
// Text helpers for messages shown to users: one way to list values, to show a number and to show
// untrusted input, plus the edit distance behind the loaders' "did you mean" hints.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace usc {

// "a, b, c" (or with another separator).
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

// A number in a message: integral values (up to 2^53) in full ("65536", "1000000"), others with 6
// significant digits as printf's %g ("0.001", "1.23457", "1e-07"); "nan", "inf", "-inf".
std::string format_number(double v);

// The shortest text that reads back to exactly `v` ("0.1", "0.000123456789", "1e+22"): for values a
// user may copy back into a config.
std::string format_exact(double v);

// Untrusted text made safe for a one-line message: printable ASCII kept, other bytes as \xNN, cut
// after 40 characters with "...".
std::string printable(const std::string& s);

// A CSV field as RFC 4180 writes it: as it is, or in double quotes (quotes doubled) when it holds a comma,
// a quote or a line break. Env ids and scenario paths may hold any of them.
std::string csv_field(const std::string& s);

// Levenshtein distance between a and b (insert, delete, substitute: cost 1 each).
size_t edit_distance(const std::string& a, const std::string& b);
// edit_distance(a, b) when it is at most `limit`, else limit + 1: only the band |i - j| <= limit of the table,
// stopping once a row exceeds the limit (O(limit * length); "did you mean" needs only near keys).
// Allocates nothing for strings of up to 127 characters.
size_t edit_distance_capped(std::string_view a, std::string_view b, size_t limit);

}  // namespace usc
