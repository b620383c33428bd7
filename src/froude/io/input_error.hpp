#pragma once
// The one exception type for bad input. Its message is the single line the user sees:
// "FILE: key 'a.b': expected ..., got ...". The command line turns it into exit code 2.
#include <stdexcept>
#include <string>

namespace froude {

class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace froude
