// SPDX-License-Identifier: MIT
/// @file type_list.hpp  Minimal compile-time type list (used for TEMPLATE_LIST_TEST_CASE and force sets).
#pragma once

#include <cstddef>
#include <type_traits>

namespace cfddem {

template <class... Ts>
struct TypeList {
  static constexpr std::size_t size = sizeof...(Ts);
};

/// True when T is one of Ts.
template <class T, class... Ts>
inline constexpr bool contains_v = (std::is_same_v<T, Ts> || ...);

}  // namespace cfddem
