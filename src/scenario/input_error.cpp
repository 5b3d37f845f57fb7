#include "scenario/input_error.hpp"

namespace drumroll {

void throw_key_error(const std::string& file, const std::string& key, const std::string& value,
                     const std::string& problem) {
  std::string msg = file + ": key '" + key + "'";
  if (!value.empty()) msg += " = " + value;
  msg += ": " + problem;
  throw InputError(msg);
}

}  // namespace drumroll
