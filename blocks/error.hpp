#pragma once
// One error type for the whole code: a message that says what, where and what to do.
#include <sstream>
#include <stdexcept>
#include <string>

namespace hopf {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// "section.key = value: what is allowed", for impossible parameter values.
template <class T>
[[noreturn]] void param_error(const char* section, const char* key, const T& value, const char* allowed) {
  std::ostringstream m;
  m << section << "." << key << " = " << value << ": " << allowed;
  throw Error(m.str());
}

}  // namespace hopf
