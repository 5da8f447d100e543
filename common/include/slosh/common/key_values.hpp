#pragma once
// "K1=V1,K2=V2" lists of spec strings (tank specs, harmonic motions): one parser, one set of error messages.
#include <map>
#include <string>
#include <string_view>

#include "slosh/common/error.hpp"

namespace slosh {

/// Splits `items` ("L=3,B=3,H=3") into key -> value. `what` names the whole input in errors ("tank spec
/// 'box:L=3'"). An item without '=' or a key given twice is an InputError.
inline std::map<std::string, std::string> split_key_values(std::string_view items, std::string_view what) {
  std::map<std::string, std::string> kv;
  while (!items.empty()) {
    const auto comma = items.find(',');
    const std::string_view item = items.substr(0, comma);
    items = comma == std::string_view::npos ? std::string_view{} : items.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos) throw InputError(fmt::format("{}: '{}' is not KEY=VALUE", what, item));
    const std::string key(item.substr(0, eq));
    if (kv.count(key)) throw InputError(fmt::format("{}: '{}' given twice", what, key));
    kv[key] = std::string(item.substr(eq + 1));
  }
  return kv;
}

}  // namespace slosh
