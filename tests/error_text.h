#pragma once
// The message of the exception a call throws ("" when it throws none): tests assert on it.
#include <string>

namespace flexnav::testing {

template <typename Exception = std::exception, typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace flexnav::testing
