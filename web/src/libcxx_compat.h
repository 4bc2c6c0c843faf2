// What the web build's older libc++ (Emscripten 3.1.6) lacks of C++20 and io/ uses, forced
// into io's sources by web/CMakeLists.txt; a newer libc++ has it, and this adds nothing.
#pragma once

#include <memory>
#include <type_traits>

#if !defined(__cpp_lib_smart_ptr_for_overwrite)
namespace std {
// An array left uninitialised, as the standard's overload for T[] does.
template <class T>
requires is_unbounded_array_v<T> unique_ptr<T> make_unique_for_overwrite(size_t n) {
  return unique_ptr<T>(new remove_extent_t<T>[n]);
}
}  // namespace std
#endif
