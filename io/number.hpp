// The one number formatter of files and messages: the shortest decimal text that reads back to the same double
// (std::to_chars), so CSV and JSON values round-trip exactly.
#pragma once

#include <string>

namespace evonav::io {

std::string number(double v);

}  // namespace evonav::io
