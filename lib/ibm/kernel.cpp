#include "ibm/kernel.hpp"

#include <stdexcept>
#include <string>

namespace rbc::ibm {

Kernel parse_kernel(std::string_view name) {
  if (name == "peskin2") return Kernel::peskin2;
  if (name == "peskin3") return Kernel::peskin3;
  if (name == "peskin4") return Kernel::peskin4;
  throw std::invalid_argument("kernel must be \"peskin2\", \"peskin3\" or \"peskin4\", not \"" +
                              std::string(name) + "\"");
}

std::string_view to_string(Kernel k) {
  return k == Kernel::peskin2 ? "peskin2" : k == Kernel::peskin3 ? "peskin3" : "peskin4";
}

}  // namespace rbc::ibm
