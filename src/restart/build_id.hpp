#pragma once
// Which build this program is: the source revision (git, "-dirty.<hash>" for uncommitted changes
// to the sources, or a hash of the sources without git), the compiler and its version, the
// compile flags with the -march target (native resolved to what it means on the build host) and
// the Bullet and Eigen versions. Generated on every build by cmake/build_id.cmake, so a commit
// changes it without a reconfigure; only the generated file recompiles.
namespace drumroll {

const char* build_identity();
// The -march target alone ("native (icelake-server)", "x86-64-v3").
const char* build_target();

}  // namespace drumroll
