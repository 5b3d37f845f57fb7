#pragma once
// Four doubles processed as one (GCC/Clang vector extensions: the compiler emits the target's SIMD
// without intrinsics). Used where a computation is a long dependency chain per item, so that four
// items advance together instead of one after another.
#include <cstdint>

namespace drumroll::dem {

using Lanes = double __attribute__((vector_size(32)));
using LaneBits = std::int64_t __attribute__((vector_size(32)));
// Eight doubles: both grains' three axes of a pair in one vector (AVX-512 holds it in one register).
using Lanes8 = double __attribute__((vector_size(64)));

inline Lanes lanes(double v) { return Lanes{} + v; }

}  // namespace drumroll::dem
