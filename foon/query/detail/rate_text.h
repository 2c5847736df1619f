#pragma once
/// A success rate as the outputs and tables print it: three significant digits ("0.95").
/// Not part of the interface.

#include <iomanip>
#include <sstream>
#include <string>

namespace foon::retrieve {

inline std::string rate_text(double rate) {
  std::ostringstream out;
  out << std::setprecision(3) << rate;
  return out.str();
}

}  // namespace foon::retrieve
