// `pipeflow film A.yaml B.yaml [...]`: side-by-side comparison films (issue 15). Runs the scenes
// together (as child processes, like a sweep's cases) or reads finished run folders, and writes
// one MP4 with their frames stacked top to bottom, each under a label.
#pragma once

#include <string>
#include <vector>

namespace pf::app {

struct FilmRequest {
  std::vector<std::string> inputs;     // scene files (run now) or finished run folders
  std::vector<std::string> labels;     // one per input, or none: "<scene name>: V = <V> m/s"
  std::vector<std::string> overrides;  // KEY=VALUE from --set, for the scenes run now
  std::string out_dir = "films";       // film.mp4, film.png and the runs of scene inputs
  int jobs = 0;                        // scenes run at once; 0: one per input
  bool quiet = false;
  bool png_frames = false;  // also out_dir/film_frames/frame_000123.png, the lossless film frames
  std::string executable;  // this program, to start the runs with
};

int film_command(const FilmRequest& request);

// The comparison film of finished runs: out_dir/film.mp4 and out_dir/film.png (its middle
// frame), with the first run's fps and bit rate; with png_frames, out_dir/film_frames/ too. Runs
// of different output.frame_interval_s are refused (exit 2). Returns an exit code (also `sweep
// --film`).
int write_run_film(const std::vector<std::string>& run_dirs, const std::vector<std::string>& labels,
                   const std::string& out_dir, bool png_frames, bool quiet);

// "<scene name>: V = <V> m/s" from a run folder's scene echo.
std::string default_film_label(const std::string& run_dir);

}  // namespace pf::app
