// What a checkpointed run (2D or 3D) keeps for its resume: where the outputs
// stood at the checkpoint (OutputMarks, the checkpoint's application blob), the
// scene's identity and the cutting back of the CSV files.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "app/scene.hpp"

namespace pf::app {

// Where the outputs stood at a checkpoint: what a resumed run continues from.
// Stored in the checkpoint's application blob as JSON.
struct OutputMarks {
  long frames = 0;
  long flow_csv_bytes = 0;
  long particles_csv_bytes = 0;
  long bed_csv_bytes = 0;  // bed layouts only
  long bed_profile_csv_bytes = 0;
  int video_segment = 0;  // a resumed run writes <scene>.part<N+1>.mp4
  double wall_time_s = 0;
  double checkpoint_every_s = 0;

  std::string to_blob() const {
    return nlohmann::json{{"frames", frames},
                          {"flow_csv_bytes", flow_csv_bytes},
                          {"particles_csv_bytes", particles_csv_bytes},
                          {"bed_csv_bytes", bed_csv_bytes},
                          {"bed_profile_csv_bytes", bed_profile_csv_bytes},
                          {"video_segment", video_segment},
                          {"wall_time_s", wall_time_s},
                          {"checkpoint_every_s", checkpoint_every_s}}
        .dump();
  }
  static OutputMarks from_blob(const std::string& blob) {
    const nlohmann::json j = nlohmann::json::parse(blob);
    OutputMarks m;
    m.frames = j.at("frames");
    m.flow_csv_bytes = j.at("flow_csv_bytes");
    m.particles_csv_bytes = j.at("particles_csv_bytes");
    m.bed_csv_bytes = j.value("bed_csv_bytes", 0L);
    m.bed_profile_csv_bytes = j.value("bed_profile_csv_bytes", 0L);
    m.video_segment = j.at("video_segment");
    m.wall_time_s = j.at("wall_time_s");
    m.checkpoint_every_s = j.at("checkpoint_every_s");
    return m;
  }
};

// The scene's identity in its checkpoints: the hash of its JSON echo.
std::string scene_hash(const Scene& scene);

// Cuts a CSV back to where it stood at the checkpoint: rows written after it
// (before a stop or a crash) are written again by the resumed run. Throws
// sim::CheckpointError when the file is shorter than that.
void truncate_csv(const std::string& path, long bytes);

}  // namespace pf::app
