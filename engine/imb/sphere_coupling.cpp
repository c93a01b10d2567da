// The 3D immersed moving boundary coupling (see sphere_coupling.hpp).
#include "engine/imb/sphere_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "engine/imb/solid_term.hpp"
#include "engine/imb/sphere_cell_volume.hpp"
#include "engine/lbm/lattice_collision.hpp"

namespace pf::imb {

namespace {

using L = lbm::D3Q19;
constexpr int kQ3 = L::kQ;
constexpr int kLoadWidth = 6;  // force and torque per sphere

int wrap(int i, int n) { return ((i % n) + n) % n; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The cells [first, last] along one axis that a sphere spanning [c - r, c + r] touches.
struct Span {
  int first, last;
};
Span cells_spanned(double centre, double radius) {
  return {static_cast<int>(std::floor(centre - radius)), static_cast<int>(std::floor(centre + radius))};
}

}  // namespace

SphereCoupling::SphereCoupling(const lbm::PipeFluidSolver& fluid, const SphereImbParameters& parameters)
    : fluid_(fluid),
      parameters_(parameters),
      global_nx_(fluid.slab().global_planes),
      n_(fluid.n()),
      periodic_cross_section_(fluid.lattice().boundary == lbm::CrossSectionBoundary::kPeriodic) {}

void SphereCoupling::trace(const SolidSphere& sphere, int index, std::vector<Cover>& covers) const {
  covers.clear();
  const double r = sphere.radius;
  if (!(r > 0)) throw std::invalid_argument("SphereCoupling: a sphere's radius must be positive");
  // A periodic axis takes the centre into [0, nx); closed ends keep it, and
  // the cells beyond them (a sphere pressed into an end wall) are left out.
  const bool closed = fluid_.lattice().closed_ends;
  const double cx =
      closed ? sphere.centre[0] : sphere.centre[0] - global_nx_ * std::floor(sphere.centre[0] / global_nx_);
  const double cy = sphere.centre[1], cz = sphere.centre[2];
  const Span sx = cells_spanned(cx, r), sy = cells_spanned(cy, r), sz = cells_spanned(cz, r);
  if (sx.last - sx.first + 1 > global_nx_ ||
      (periodic_cross_section_ && std::max(sy.last - sy.first, sz.last - sz.first) + 1 > n_))
    throw std::invalid_argument("SphereCoupling: a sphere must be smaller than the periodic box");
  const AxisSlab& slab = fluid_.slab();
  for (int k = sz.first; k <= sz.last; ++k) {
    const int kk = periodic_cross_section_ ? wrap(k, n_) : k;
    if (kk < 0 || kk >= n_) continue;
    for (int j = sy.first; j <= sy.last; ++j) {
      const int jj = periodic_cross_section_ ? wrap(j, n_) : j;
      if (jj < 0 || jj >= n_ || !fluid_.is_fluid(jj, kk)) continue;
      for (int x = sx.first; x <= sx.last; ++x) {
        if (closed && (x < 0 || x >= global_nx_)) continue;
        const int local = wrap(x, global_nx_) - slab.first;
        if (local < 0 || local >= slab.planes) continue;
        const double fraction = sphere_cell_fraction(x - cx, j - cy, k - cz, r);
        if (fraction <= 0.0) continue;
        covers.push_back({fluid_.index(local, jj, kk), index, fraction,
                          {x + 0.5 - cx, j + 0.5 - cy, k + 0.5 - cz}});
      }
    }
  }
}

void SphereCoupling::map(std::span<const SolidSphere> spheres) {
  const std::size_t count = spheres.size();
  bool changed = geometry_.size() != count;
  if (changed) geometry_.assign(count, SphereGeometry{});
  std::vector<char> moved(count, 0);
  // Each moved sphere is traced on its own: the same covers for any thread count.
#pragma omp parallel for schedule(dynamic) if (count > 4)
  for (std::size_t s = 0; s < count; ++s) {
    SphereGeometry& g = geometry_[s];
    const SolidSphere& sphere = spheres[s];
    if (g.mapped && g.centre == sphere.centre && g.radius == sphere.radius) continue;
    trace(sphere, static_cast<int>(s), g.covers);
    g.centre = sphere.centre;
    g.radius = sphere.radius;
    g.mapped = true;
    moved[s] = 1;
  }
  changed = changed || std::find(moved.begin(), moved.end(), 1) != moved.end();
  if (changed) merge();
}

void SphereCoupling::merge() {
  covers_.clear();
  for (const SphereGeometry& g : geometry_) covers_.insert(covers_.end(), g.covers.begin(), g.covers.end());
  std::sort(covers_.begin(), covers_.end(), [](const Cover& a, const Cover& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.sphere < b.sphere;
  });
  cells_.clear();
  cell_starts_.clear();
  fraction_.clear();
  for (std::size_t c = 0; c < covers_.size(); ++c) {
    if (c == 0 || covers_[c].cell != covers_[c - 1].cell) {
      cell_starts_.push_back(c);
      cells_.push_back(covers_[c].cell);
      fraction_.push_back(0.0);
    }
    fraction_.back() = std::min(1.0, fraction_.back() + covers_[c].fraction);
  }
  cell_starts_.push_back(covers_.size());
  captured_ = false;
}

void SphereCoupling::blend_solid_velocity(std::span<const SolidSphere> spheres, std::span<double> ux,
                                          std::span<double> uy, std::span<double> uz) const {
  const std::span<double> u[3] = {ux, uy, uz};
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    Vec3 us{};
    double covered = 0;
    for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) {
      const Cover& cover = covers_[c];
      for (int a = 0; a < 3; ++a) us[a] += cover.fraction * spheres[cover.sphere].velocity[a];
      covered += cover.fraction;
    }
    const double eps = fraction_[k];
    for (int a = 0; a < 3; ++a) u[a][cells_[k]] = (1.0 - eps) * u[a][cells_[k]] + eps * us[a] / covered;
  }
}

void SphereCoupling::capture_streamed(const lbm::PipeFluidSolver& fluid) {
  if (&fluid != &fluid_) throw std::logic_error("SphereCoupling: a different fluid than it was built for");
  const long count = static_cast<long>(cells_.size());
  streamed_.resize(std::size_t(count) * kQ3);
  rho_.resize(count);
  u_.resize(count);
  tau_.resize(count);
  const lbm::CollisionParameters& collision = fluid.collision();
  const double cs = collision.smagorinsky_constant;
  const lbm::Vector<3> accel = fluid.body_acceleration();
#pragma omp parallel for schedule(static)
  for (long k = 0; k < count; ++k) {
    double f[kQ3];
    fluid.streamed_populations(cells_[k], f);
    std::copy(f, f + kQ3, streamed_.begin() + k * kQ3);
    const lbm::Moments<L> m = lbm::lattice_moments<L>(f, accel);
    rho_[k] = m.rho;
    u_[k] = m.u;
    // B depends on the cell's LES relaxation time, the one the kernel will use (on top of the
    // near-wall model's base value where one is set).
    const double tau0 = fluid.base_relaxation(cells_[k]);
    tau_[k] = cs == 0.0 ? tau0 : lbm::lattice_les_relaxation<L>(f, accel, tau0, 18.0 * cs * cs).tau;
  }
  captured_ = true;
}

void SphereCoupling::collide(lbm::PipeFluidSolver& fluid, std::span<const SolidSphere> spheres,
                             std::vector<SphereLoad>& loads) {
  if (&fluid != &fluid_) throw std::logic_error("SphereCoupling: a different fluid than it was built for");
  if (!captured_)
    throw std::logic_error("SphereCoupling::collide: call capture_streamed() before the fluid's step()");
  if (spheres.size() != geometry_.size())
    throw std::invalid_argument("SphereCoupling::collide: not the spheres last mapped");
  const long count = static_cast<long>(cells_.size());
  exchange_.resize(count);
  const bool with_rotation = parameters_.solid_velocity == SolidVelocity::kWithRotation;
#pragma omp parallel for schedule(static)
  for (long k = 0; k < count; ++k) {
    const double eps = fraction_[k];
    // A fully covered cell has B = 1 under either weighting.
    const double weight = eps < 1.0 ? imb_weight(parameters_.weighting, eps, tau_[k]) : 1.0;
    // The solid velocity: the fraction-weighted mean over the spheres in the cell.
    Vec3 us{};
    double covered = 0;
    for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) {
      const Cover& cover = covers_[c];
      const SolidSphere& sphere = spheres[cover.sphere];
      const Vec3 spin = with_rotation ? cross(sphere.angular_velocity, cover.offset) : Vec3{};
      for (int a = 0; a < 3; ++a) us[a] += cover.fraction * (sphere.velocity[a] + spin[a]);
      covered += cover.fraction;
    }
    for (double& v : us) v /= covered;
    double collided[kQ3], streamed[kQ3];
    fluid.cell_populations(cells_[k], collided);
    std::copy_n(streamed_.begin() + k * kQ3, kQ3, streamed);
    exchange_[k] = blend_solid_term<L>(collided, streamed, rho_[k], u_[k], us, weight);
    fluid.set_cell_populations(cells_[k], collided);
  }
  captured_ = false;
  // The spheres take the opposite of what the fluid gained, shared by their
  // fraction of the cell; each plane's sums in cell order, then the planes in
  // global order, so the loads depend on neither thread nor rank count.
  const std::size_t sphere_count = spheres.size();
  const int width = static_cast<int>(kLoadWidth * sphere_count);
  loads.assign(sphere_count, SphereLoad{});
  if (width > 0) {
    const int planes = fluid.nx();
    std::vector<double> per_plane(std::size_t(planes) * width, 0.0);
    for (long k = 0; k < count; ++k) {
      double covered = 0;
      for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) covered += covers_[c].fraction;
      double* plane = per_plane.data() + (cells_[k] % planes) * width;
      for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) {
        const Cover& cover = covers_[c];
        const double share = cover.fraction / covered;
        const Vec3 force = {-exchange_[k][0] * share, -exchange_[k][1] * share, -exchange_[k][2] * share};
        const Vec3 torque = cross(cover.offset, force);
        double* sums = plane + kLoadWidth * cover.sphere;
        for (int a = 0; a < 3; ++a) {
          sums[a] += force[a];
          sums[3 + a] += torque[a];
        }
      }
    }
    const std::unique_ptr<bool[]> maximum(new bool[width]());
    const std::vector<double> totals = axis_totals(fluid.communicator(), fluid.slab(), per_plane, width,
                                                   std::span<const bool>(maximum.get(), width));
    for (std::size_t s = 0; s < sphere_count; ++s)
      for (int a = 0; a < 3; ++a) {
        loads[s].force[a] = totals[kLoadWidth * s + a];
        loads[s].torque[a] = totals[kLoadWidth * s + 3 + a];
      }
  }
  // The ghost planes were filled from the populations before the blend.
  fluid.exchange_halo();
}

lbm::PipeStepTotals SphereCoupling::step(lbm::PipeFluidSolver& fluid, std::span<const SolidSphere> spheres,
                                         std::vector<SphereLoad>& loads) {
  capture_streamed(fluid);
  const lbm::PipeStepTotals totals = fluid.step();
  collide(fluid, spheres, loads);
  return totals;
}

}  // namespace pf::imb
