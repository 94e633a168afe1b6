#pragma once
// The version of this build of octamp.

#include <string>

namespace octamp::installation {

/// The project version, e.g. "0.1.0".
[[nodiscard]] std::string project_version();

/// The git commit the build was made from ("5c1402e2687b", "+changes" appended when the tree
/// differed from it), empty when built outside a checkout.
[[nodiscard]] std::string git_commit();

/// "0.1.0 (5c1402e2687b)", or the bare version outside a checkout: what batches record.
[[nodiscard]] std::string build_version();

}  // namespace octamp::installation
