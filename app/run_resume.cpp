// Resume helpers (see run_resume.hpp).
#include "app/run_resume.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "app/scene_json.hpp"
#include "engine/sim/checkpoint.hpp"

namespace pf::app {

namespace fs = std::filesystem;

std::string scene_hash(const Scene& scene) {
  return sim::hash_hex(sim::fnv1a_64(scene_to_json(scene).dump()));
}

void truncate_csv(const std::string& path, long bytes) {
  std::error_code ec;
  if (!fs::exists(path) || static_cast<long>(fs::file_size(path)) < bytes)
    throw sim::CheckpointError(fmt::format("{} is shorter than at the checkpoint ({} bytes): the run "
                                           "folder does not belong to this checkpoint",
                                           path, bytes));
  fs::resize_file(path, static_cast<std::uintmax_t>(bytes), ec);
  if (ec) throw sim::CheckpointError(fmt::format("cannot cut back {}: {}", path, ec.message()));
}


}  // namespace pf::app
