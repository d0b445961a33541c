// Which hydroride wrote a result: the project's version and the git commit it was built
// from ("unknown" outside a git checkout). `hydroride --version` prints both, and every
// JSON result that describes a run carries them as "version" and "commit".
#pragma once

#include <filesystem>

#include "hydroride/studies/atomic_file.hpp"

namespace hydroride::studies {

const char* project_version();
const char* build_commit();

// Sets root["version"] and root["commit"] of a JSON object (nlohmann's json or
// ordered_json): the one place the two fields are named.
template <typename Json>
void stamp_version(Json& root) {
  root["version"] = project_version();
  root["commit"] = build_commit();
}

// A run's JSON record: `root` stamped (stamp_version), then written to `file` whole or not
// at all, indented by two with a newline at the end, as every record of a run is.
template <typename Json>
void write_stamped_json(const std::filesystem::path& file, Json& root) {
  stamp_version(root);
  write_file_atomically(file, root.dump(2) + "\n");
}

}  // namespace hydroride::studies
