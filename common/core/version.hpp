#pragma once
/// Program version and the git commit of the build (generated at build time).

namespace common {

/// Project version "major.minor.patch".
const char* program_version();
/// Short git commit of the source tree, with "-dirty" for uncommitted changes, or "unknown".
const char* git_commit();

} // namespace common
