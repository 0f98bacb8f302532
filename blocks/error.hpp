#pragma once
// One error type for the whole code: a message that says what, where and what to do.
#include <stdexcept>
#include <string>

namespace hopf {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace hopf
