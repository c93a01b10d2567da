// VTK XML writers (vtkXMLImageDataWriter / vtkXMLPolyDataWriter, raw appended, zlib) and the .pvd.
#include "render/vtk_data_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <stdexcept>

namespace pf::render {
namespace {

vtkNew<vtkDoubleArray> scalar_array(const char* name, std::span<const double> values) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfValues(vtkIdType(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

template <class Writer>
void finish_write(Writer* writer, const std::filesystem::path& path) {
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1) throw std::runtime_error("cannot write VTK file " + path.string());
}

// An image of cells (points_z = 1: a 2D image) with cell data "velocity" (3 components) and
// "speed" from velocity(n) = {u_x, u_y, u_z} of cell n.
template <class Velocity>
vtkSmartPointer<vtkImageData> velocity_image(int nx, int ny, int points_z, double dx,
                                             std::size_t cells, Velocity&& velocity_of) {
  vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx + 1, ny + 1, points_z);
  image->SetSpacing(dx, dx, dx);
  image->SetOrigin(0, 0, 0);
  vtkNew<vtkDoubleArray> velocity, speed;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(vtkIdType(cells));
  speed->SetName("speed");
  speed->SetNumberOfValues(vtkIdType(cells));
  for (std::size_t n = 0; n < cells; ++n) {
    const std::array<double, 3> u = velocity_of(n);
    velocity->SetTuple3(vtkIdType(n), u[0], u[1], u[2]);
    speed->SetValue(vtkIdType(n), u[2] == 0 ? std::hypot(u[0], u[1]) : std::hypot(u[0], u[1], u[2]));
  }
  image->GetCellData()->AddArray(velocity);
  image->GetCellData()->AddArray(speed);
  return image;
}

void create_output_directory(const std::filesystem::path& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw std::runtime_error("cannot create " + directory.string() + ": " + ec.message());
}

std::string record_index(long record) {
  char index[32];
  std::snprintf(index, sizeof index, "%06ld", record);
  return index;
}

}  // namespace

void write_vti(const FrameData& f, const std::filesystem::path& path) {
  const std::size_t cells = std::size_t(f.nx) * f.ny;
  if (f.ux_m_s.size() != cells || f.uy_m_s.size() != cells) {
    throw std::invalid_argument("write_vti: velocity arrays must have nx*ny values for " + path.string());
  }
  vtkSmartPointer<vtkImageData> image = velocity_image(
      f.nx, f.ny, 1, f.dx_m, cells,
      [&f](std::size_t n) { return std::array<double, 3>{f.ux_m_s[n], f.uy_m_s[n], 0.0}; });
  if (f.density_kg_m3.size() == cells) image->GetCellData()->AddArray(scalar_array("density", f.density_kg_m3));
  if (f.solid_fraction.size() == cells) {
    image->GetCellData()->AddArray(scalar_array("solid_fraction", f.solid_fraction));
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  finish_write(writer.Get(), path);
}

void write_vtp(std::span<const ParticleGlyph> particles, const std::filesystem::path& path) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> id, order;
  vtkNew<vtkDoubleArray> radius, velocity;
  id->SetName("id");
  order->SetName("saltation_order");
  radius->SetName("radius");
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  for (const ParticleGlyph& p : particles) {
    verts->InsertNextCell(1);
    verts->InsertCellPoint(points->InsertNextPoint(p.x_m, p.y_m, p.z_m));
    id->InsertNextValue(p.id);
    order->InsertNextValue(p.saltation_order);
    radius->InsertNextValue(p.radius_m);
    velocity->InsertNextTuple3(p.vx_m_s, p.vy_m_s, p.vz_m_s);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{id, radius, order, velocity}) {
    poly->GetPointData()->AddArray(a);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(poly);
  finish_write(writer.Get(), path);
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    char time[64];
    for (const PvdEntry& e : entries) {
      std::snprintf(time, sizeof time, "%.9g", e.time_s);
      out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"" << e.part
          << "\" file=\"" << e.file << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

std::vector<PvdEntry> read_pvd_records_before(const std::filesystem::path& path, long records) {
  std::vector<PvdEntry> kept;
  std::ifstream in(path);
  if (!in) return kept;
  // write_pvd's own lines: <DataSet timestep="T" group="" part="P" file="F"/>.
  static const std::regex dataset(
      R"re(<DataSet timestep="([^"]*)" group="" part="([0-9]+)" file="([^"]*_([0-9]+)\.[a-z]+)"/>)re");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (!std::regex_search(line, m, dataset)) continue;
    if (std::stol(m[4].str()) >= records) continue;
    kept.push_back({std::stod(m[1].str()), std::stoi(m[2].str()), m[3].str()});
  }
  return kept;
}

VtkDataWriter::VtkDataWriter(std::filesystem::path directory, std::string scene_name,
                             long first_record)
    : directory_(std::move(directory)), scene_name_(std::move(scene_name)), frames_(first_record) {
  create_output_directory(directory_);
  if (first_record > 0) entries_ = read_pvd_records_before(pvd_path(), first_record);
}

void VtkDataWriter::write(const FrameData& frame) {
  const std::string index = record_index(frames_);
  const std::string fluid = scene_name_ + "_fluid_" + index + ".vti";
  const std::string parts = scene_name_ + "_particles_" + index + ".vtp";
  write_vti(frame, directory_ / fluid);
  write_vtp(frame.particles, directory_ / parts);
  entries_.push_back({frame.time_s, 0, fluid});
  entries_.push_back({frame.time_s, 1, parts});
  write_pvd(pvd_path(), entries_);
  ++frames_;
}

void write_volume_vti(const VolumeData& v, const std::filesystem::path& path) {
  const std::size_t cells = std::size_t(v.nx) * v.ny * v.nz;
  if (v.ux_m_s.size() != cells || v.uy_m_s.size() != cells || v.uz_m_s.size() != cells)
    throw std::invalid_argument("write_volume_vti: velocity arrays must have nx*ny*nz values for " +
                                path.string());
  vtkSmartPointer<vtkImageData> image =
      velocity_image(v.nx, v.ny, v.nz + 1, v.dx_m, cells, [&v](std::size_t n) {
        return std::array<double, 3>{v.ux_m_s[n], v.uy_m_s[n], v.uz_m_s[n]};
      });
  if (v.density_kg_m3.size() == cells) image->GetCellData()->AddArray(scalar_array("density", v.density_kg_m3));
  if (v.solid.size() == cells) image->GetCellData()->AddArray(scalar_array("solid", v.solid));
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  finish_write(writer.Get(), path);
}

VolumeSeriesWriter::VolumeSeriesWriter(std::filesystem::path directory, std::string scene_name,
                                       long first_record)
    : directory_(std::move(directory)), scene_name_(std::move(scene_name)), frames_(first_record) {
  create_output_directory(directory_);
  if (first_record > 0) entries_ = read_pvd_records_before(pvd_path(), first_record);
}

void VolumeSeriesWriter::write(const VolumeData& volume) {
  const std::string index = record_index(frames_);
  const std::string file = scene_name_ + "_volume_" + index + ".vti";
  write_volume_vti(volume, directory_ / file);
  entries_.push_back({volume.time_s, 0, file});
  if (!volume.particles.empty()) {
    const std::string parts = scene_name_ + "_volume_particles_" + index + ".vtp";
    write_vtp(volume.particles, directory_ / parts);
    entries_.push_back({volume.time_s, 1, parts});
  }
  write_pvd(pvd_path(), entries_);
  ++frames_;
}

}  // namespace pf::render
