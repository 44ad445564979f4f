#pragma once
// One error type for every bad input: the message already names the file, line and field.
#include <stdexcept>
#include <string>

namespace usc {

// Always one line: control characters from user input (a "\n" inside a YAML key, say) are escaped.
std::string one_line(const std::string& msg);

class UscError : public std::runtime_error {
 public:
  explicit UscError(const std::string& msg) : std::runtime_error(one_line(msg)) {}
};

// "file:line:column: field: message" (line/column 1-based; 0 means unknown and is omitted).
std::string located(const std::string& file, int line, int column, const std::string& field,
                    const std::string& message);

}  // namespace usc
