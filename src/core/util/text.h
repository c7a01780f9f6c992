#pragma once
#include <string>
#include <string_view>

namespace skin {
// Number formatting shared by the OBJ writer and reports: %.9g, C locale.
std::string formatG9(double v);
std::string fileNameOf(std::string_view path);
// Case-sensitive match of a value against an index or a name, used by --animation and --joint.
bool parseIndex(std::string_view s, int& out);
}  // namespace skin
