// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_SUPPORT_TEST_DATA_H
#define RESY_TEST_SUPPORT_TEST_DATA_H

#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ReSy_test {

/// path of a mesh written by others (`$RESY_EXTERNAL_DATA/name`, else `../shared/data/meshes/name`),
/// or nothing when it is absent; callers then WARN and return (the test is skipped with a message)
std::optional<std::string> external_mesh(const std::string& name);

/// a fresh temporary file path ending in `suffix` (removed at process exit is not promised)
std::string temporary_path(const std::string& suffix);

/// reverses the stored vertex order of each triangle with probability `fraction` (deterministic in `seed`)
ReSy::Triangle_soup randomly_reversed(const ReSy::Triangle_soup& soup, double fraction, std::uint32_t seed);

/// a grid of (nu x nv) quads over [0,1]^2 split into triangles, with the side identifications of
/// `kind`: "disk", "cylinder", "torus", "mobius" or "klein"; vertices are identified by index
ReSy::Triangle_soup grid_surface(const std::string& kind, int nu, int nv);

/// runs `body` in a child process whose files may not grow beyond `max_file_bytes` (RLIMIT_FSIZE,
/// with SIGXFSZ ignored so that writes fail with EFBIG instead of killing it, as on a full disk);
/// returns the value `body` returned, or -1 if the child did not exit normally
int run_with_file_size_limit(std::size_t max_file_bytes, const std::function<int()>& body);

/// the names of the entries of folder `dir` (not recursive), sorted
std::vector<std::string> folder_entries(const std::string& dir);

/// true when meshes written by others must be present (the environment variable
/// RESY_REQUIRE_EXTERNAL_DATA is set to a non-empty value other than 0, as `.ci/run` does)
bool external_data_required();

} // namespace ReSy_test

// Skips the test with a message where the shared meshes are absent, but fails it where they are
// required (in CI), so that a missing data folder never passes as an empty test.
#define RESY_REQUIRE_EXTERNAL_MESH(var, name)                                                                          \
  const auto var##_opt = ReSy_test::external_mesh(name);                                                               \
  if(!var##_opt) {                                                                                                     \
    if(ReSy_test::external_data_required())                                                                            \
      FAIL("external mesh " << name << " not found, and RESY_REQUIRE_EXTERNAL_DATA is set");                           \
    WARN("skipped: external mesh " << name << " not found (set RESY_EXTERNAL_DATA)");                                  \
    return;                                                                                                            \
  }                                                                                                                    \
  const std::string var = *var##_opt

#endif // RESY_TEST_SUPPORT_TEST_DATA_H
