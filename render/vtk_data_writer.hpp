// VTK XML output for ParaView: .vti fluid fields, .vtp particles, and a .pvd time collection.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_data.hpp"
#include "render/volume_data.hpp"

namespace pf::render {

// Fluid as cell data on an image of nx x ny cells (spacing dx, origin 0): "velocity" (m/s, 3
// components, z = 0), "speed" (m/s), and "density" (kg/m^3) and "solid_fraction" when given.
void write_vti(const FrameData& frame, const std::filesystem::path& path);
// Particles as vertices at their centres (x, y, z_m) with point data "id", "radius" (m),
// "saltation_order" and "velocity" (m/s, 3 components).
void write_vtp(std::span<const ParticleGlyph> particles, const std::filesystem::path& path);

struct PvdEntry {
  double time_s;
  int part;          // 0 fluid, 1 particles: ParaView opens the collection as a multiblock
  std::string file;  // relative to the .pvd's folder
};
// Writes the collection to path.tmp and renames it over path, so a reader never sees half a file.
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);
// The entries of a collection that write_pvd wrote whose file is record number < records
// (<name>_000123.<ext>): what a resumed run keeps of the run it continues. None when the file
// is missing.
std::vector<PvdEntry> read_pvd_records_before(const std::filesystem::path& path, long records);

// One .vti + .vtp per record in directory, named <scene>_fluid_000123.vti and
// <scene>_particles_000123.vtp, and <scene>.pvd rewritten after each record. A resumed run
// starts at record first_record and keeps the collection's earlier records.
class VtkDataWriter {
 public:
  VtkDataWriter(std::filesystem::path directory, std::string scene_name, long first_record = 0);
  void write(const FrameData& frame);
  long frames_written() const { return frames_; }
  std::filesystem::path pvd_path() const { return directory_ / (scene_name_ + ".pvd"); }

 private:
  std::filesystem::path directory_;
  std::string scene_name_;
  std::vector<PvdEntry> entries_;
  long frames_ = 0;
};

// A 3D fluid (the 3D pipe) as cell data on an nx x ny x nz image: "velocity" (m/s, 3
// components), "speed", and "density" and "solid" when given.
void write_volume_vti(const VolumeData& volume, const std::filesystem::path& path);

// One <scene>_volume_000123.vti per record in directory, with <scene>_volume_particles_000123.vtp
// when the volume has particles, and <scene>_volume.pvd rewritten after each; resumed as
// VtkDataWriter.
class VolumeSeriesWriter {
 public:
  VolumeSeriesWriter(std::filesystem::path directory, std::string scene_name,
                     long first_record = 0);
  void write(const VolumeData& volume);
  long frames_written() const { return frames_; }
  std::filesystem::path pvd_path() const { return directory_ / (scene_name_ + "_volume.pvd"); }

 private:
  std::filesystem::path directory_;
  std::string scene_name_;
  std::vector<PvdEntry> entries_;
  long frames_ = 0;
};

}  // namespace pf::render
