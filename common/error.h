#pragma once
// One error type for every bad input: the message already names the file, line and field.
#include <stdexcept>
#include <string>
#include <utility>

namespace usc {

// Always one line: control characters from user input (a "\n" inside a YAML key, say) are escaped.
std::string one_line(const std::string& msg);

class UscError : public std::runtime_error {
 public:
  explicit UscError(const std::string& msg) : std::runtime_error(one_line(msg)) {}
};

// An error about one named input the user gave (kind "env": an env id or scenario path). Layers below the
// command line name the thing, not a flag; the CLI puts the flag that carried it in front (cli/main.cpp).
class InputError : public UscError {
 public:
  InputError(std::string kind, const std::string& msg) : UscError(msg), kind_(std::move(kind)) {}
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
};

// "file:line:column: field: message" (line/column 1-based; 0 means unknown and is omitted).
std::string located(const std::string& file, int line, int column, const std::string& field,
                    const std::string& message);

}  // namespace usc
