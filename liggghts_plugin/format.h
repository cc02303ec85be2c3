// printf into a std::string: the fixes' error and log messages.
#pragma once

#include <cstdio>
#include <string>

namespace gibm {

template <typename... Values>
std::string format(const char* fmt, Values... values) {
  char buf[768];
  std::snprintf(buf, sizeof buf, fmt, values...);
  return buf;
}

}  // namespace gibm
