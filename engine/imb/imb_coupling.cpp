// Immersed moving boundary coupling (see imb_coupling.hpp).
#include "engine/imb/imb_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/imb/circle_cell_area.hpp"
#include "engine/lbm/streaming.hpp"

namespace pf::imb {

namespace {

// The covered area of cell [i, i+1] x [j, j+1]: 1 or 0 from the nearest and
// farthest points of the cell where that decides, the exact closed form only
// for the ring of cells the circle cuts (from the grid lines' antiderivatives).
double cell_area(const SolidBody& body, const CircleQuadrants& quadrants,
                 const CircleQuadrants::VerticalLine* left, const CircleQuadrants::HorizontalLine* bottom,
                 int i, int j) {
  const double r2 = body.radius * body.radius;
  const double dx0 = i - body.x, dx1 = i + 1 - body.x;
  const double dy0 = j - body.y, dy1 = j + 1 - body.y;
  const double far_x = std::max(dx0 * dx0, dx1 * dx1), far_y = std::max(dy0 * dy0, dy1 * dy1);
  if (far_x + far_y <= r2) return 1.0;
  const double near_x = dx0 > 0 ? dx0 : (dx1 < 0 ? dx1 : 0.0);
  const double near_y = dy0 > 0 ? dy0 : (dy1 < 0 ? dy1 : 0.0);
  if (near_x * near_x + near_y * near_y >= r2) return 0.0;
  return quadrants.rectangle(left[0], left[1], bottom[0], bottom[1], 1.0);
}

template <class Cover>
bool same_cells(const std::vector<Cover>& a, const std::vector<Cover>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].cell != b[k].cell) return false;
  return true;
}

enum BodyChange : char { kUnmoved = 0, kMovedWithinItsCells = 1, kCellsChanged = 2 };

}  // namespace

ImbCoupling::ImbCoupling(int nx, int ny, const ImbParameters& parameters, lbm::BoundaryY boundary)
    : nx_(nx),
      ny_(ny),
      parameters_(parameters),
      boundary_(boundary),
      solid_fraction_(static_cast<std::size_t>(nx) * ny, 0.0) {}

void ImbCoupling::set_static_solid(std::span<const std::uint32_t> cells) {
  static_covers_.clear();
  for (const std::uint32_t cell : cells) {
    if (cell >= solid_fraction_.size()) throw std::out_of_range("static solid cell off the lattice");
    static_covers_.push_back({cell, kStaticSolid, 0, 1.0, 0.0, 0.0});
  }
  static_changed_ = true;
}

void ImbCoupling::trace_body(const SolidBody& body, int index, std::vector<Cover>& covers) const {
  covers.clear();
  const int i0 = static_cast<int>(std::floor(body.x - body.radius));
  const int i1 = static_cast<int>(std::floor(body.x + body.radius));
  const int j0 = std::max(0, static_cast<int>(std::floor(body.y - body.radius)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor(body.y + body.radius)));
  if (j1 < j0) return;
  const CircleQuadrants quadrants(body.radius);
  // The calling thread's grid lines: a bed traces hundreds of bodies a step.
  thread_local std::vector<CircleQuadrants::VerticalLine> columns;
  thread_local std::vector<CircleQuadrants::HorizontalLine> rows;
  columns.resize(i1 - i0 + 2);
  rows.resize(j1 - j0 + 2);
  for (int i = i0; i <= i1 + 1; ++i) columns[i - i0] = quadrants.vertical(i - body.x);
  for (int j = j0; j <= j1 + 1; ++j) rows[j - j0] = quadrants.horizontal(j - body.y);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const double area = cell_area(body, quadrants, &columns[i - i0], &rows[j - j0], i, j);
      if (area <= 0.0) continue;
      const int wrapped = lbm::wrap(((i % nx_) + nx_) % nx_, nx_);
      const std::uint32_t cell = static_cast<std::uint32_t>(j) * nx_ + wrapped;
      covers.push_back({cell, index, static_cast<std::uint32_t>(covers.size()), area,
                        i + 0.5 - body.x, j + 0.5 - body.y});
    }
  }
}

void ImbCoupling::map(std::span<const SolidBody> bodies) {
  const std::size_t n = bodies.size();
  const bool new_set = geometry_.size() != n;
  if (new_set) geometry_.assign(n, BodyGeometry{});
  traced_.resize(n);
  cells_changed_.assign(n, kUnmoved);
  // Each moved body is traced on its own (the ring's areas are the cost), in
  // parallel for large sets: the same result for any thread count. (Tracing
  // the validation's five beads in parallel on two threads made the mapping
  // about 25% slower, 2026-12-17.)
#pragma omp parallel for schedule(dynamic) if (n > 32)
  for (std::size_t b = 0; b < n; ++b) {
    BodyGeometry& g = geometry_[b];
    const SolidBody& body = bodies[b];
    if (g.mapped && g.x == body.x && g.y == body.y && g.radius == body.radius) continue;
    trace_body(body, static_cast<int>(b), traced_[b]);
    const bool same = g.mapped && same_cells(g.covers, traced_[b]);
    cells_changed_[b] = same ? kMovedWithinItsCells : kCellsChanged;
    g.covers.swap(traced_[b]);
    g.x = body.x;
    g.y = body.y;
    g.radius = body.radius;
    g.mapped = true;
  }
  if (new_set || static_changed_) {
    merge_covers();
    return;
  }
  if (std::find(cells_changed_.begin(), cells_changed_.end(), kCellsChanged) != cells_changed_.end()) {
    remerge_changed_bodies();
    return;
  }
  bool moved = false;
  for (std::size_t b = 0; b < n; ++b) {
    if (cells_changed_[b] == kUnmoved) continue;
    moved = true;
    const BodyGeometry& g = geometry_[b];
    for (std::size_t j = 0; j < g.covers.size(); ++j) covers_[g.merged_at[j]] = g.covers[j];
  }
  if (moved) refresh_fractions();
}

void ImbCoupling::map(std::span<const SolidBody> bodies, lbm::FluidSolver& fluid) {
  map(bodies);
  if (covered_by_ != &fluid || covered_generation_ != generation_ || fluid.covered().size() != cells_.size()) {
    fluid.set_covered_cells(cells_);
    covered_by_ = &fluid;
    covered_generation_ = generation_;
  }
  lbm::CoveredCells& covered = fluid.covered();
  covered.set_weighting(parameters_.weighting);
  double* const fraction = covered.solid_fraction();
  double* const velocity_x = covered.solid_velocity_x();
  double* const velocity_y = covered.solid_velocity_y();
  const auto cover_velocity = [&](const Cover& cover, double& vx, double& vy) {
    vx = vy = 0;
    if (cover.body == kStaticSolid) return;  // at rest
    const SolidBody& b = bodies[cover.body];
    vx = b.vx;
    vy = b.vy;
    if (parameters_.solid_velocity == SolidVelocity::kWithRotation) {
      vx -= b.omega * cover.ry;
      vy += b.omega * cover.rx;
    }
  };
  // Per cell, the solid velocity is the fraction-weighted mean over the bodies
  // in it (one body for all but a few cells, whose velocity is the cell's).
  const std::size_t n = cells_.size();
  for (std::size_t k = 0; k < n; ++k) {
    fraction[k] = solid_fraction_[cells_[k]];
    if (cell_starts_[k + 1] - cell_starts_[k] == 1) {
      cover_velocity(covers_[cell_starts_[k]], velocity_x[k], velocity_y[k]);
      continue;
    }
    double us_x = 0, us_y = 0, covered_fraction = 0;
    for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) {
      double vx, vy;
      cover_velocity(covers_[c], vx, vy);
      covered_fraction += covers_[c].fraction;
      us_x += covers_[c].fraction * vx;
      us_y += covers_[c].fraction * vy;
    }
    const double inv_covered = 1.0 / covered_fraction;
    velocity_x[k] = us_x * inv_covered;
    velocity_y[k] = us_y * inv_covered;
  }
  mapped_motion_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b)
    mapped_motion_[b] = {bodies[b].vx, bodies[b].vy, bodies[b].omega};
}

namespace {

// A stable counting sort of `in` into `out` by key(cover) in [0, buckets).
template <class Cover, class Key>
void stable_bucket_sort(const std::vector<Cover>& in, std::vector<Cover>& out, int buckets, Key key,
                        std::vector<std::size_t>& offsets) {
  offsets.assign(static_cast<std::size_t>(buckets) + 1, 0);
  for (const Cover& c : in) ++offsets[key(c) + 1];
  for (int b = 0; b < buckets; ++b) offsets[b + 1] += offsets[b];
  out.resize(in.size());
  for (const Cover& c : in) out[offsets[key(c)]++] = c;
}

}  // namespace

// All covers in (cell, body) order: the static solid's first (its body index is -1), then each
// body's in index order, sorted stably by column and then by row. The two passes are linear in
// the covers; an insertion sort within each row went quadratic for a bed with tens of bodies per
// row, and was 15% of a 300-bead run's time.
void ImbCoupling::merge_covers() {
  for (std::uint32_t c : cells_) solid_fraction_[c] = 0.0;
  unsorted_covers_.assign(static_covers_.begin(), static_covers_.end());
  for (const BodyGeometry& g : geometry_)
    unsorted_covers_.insert(unsorted_covers_.end(), g.covers.begin(), g.covers.end());
  const std::uint32_t nx = static_cast<std::uint32_t>(nx_);
  stable_bucket_sort(unsorted_covers_, sorted_by_column_, nx_,
                     [nx](const Cover& c) { return c.cell % nx; }, bucket_offsets_);
  stable_bucket_sort(sorted_by_column_, covers_, ny_, [nx](const Cover& c) { return c.cell / nx; },
                     bucket_offsets_);
  index_merged_covers();
}

namespace {

// The order merge_covers() leaves covers in: by cell, then by body (the static solid's -1
// first), then in the body's own tracing order. It is a total order on one map's covers.
template <class Cover>
bool merged_before(const Cover& a, const Cover& b) {
  if (a.cell != b.cell) return a.cell < b.cell;
  if (a.body != b.body) return a.body < b.body;
  return a.index_in_body < b.index_in_body;
}

}  // namespace

// A bed's bodies cross cell boundaries a few at a time: their fresh covers, sorted, are merged
// into the kept ones in one linear pass, instead of re-sorting every body's covers. The order
// is merge_covers()'s exactly, so the loads summed in that order are the same bits.
void ImbCoupling::remerge_changed_bodies() {
  fresh_covers_.clear();
  for (std::size_t b = 0; b < geometry_.size(); ++b) {
    const BodyGeometry& g = geometry_[b];
    if (cells_changed_[b] == kCellsChanged) {
      fresh_covers_.insert(fresh_covers_.end(), g.covers.begin(), g.covers.end());
    } else if (cells_changed_[b] == kMovedWithinItsCells) {
      for (std::size_t j = 0; j < g.covers.size(); ++j) covers_[g.merged_at[j]] = g.covers[j];
    }
  }
  std::sort(fresh_covers_.begin(), fresh_covers_.end(), merged_before<Cover>);
  for (std::uint32_t c : cells_) solid_fraction_[c] = 0.0;
  const auto kept = [this](const Cover& c) {
    return c.body == kStaticSolid || cells_changed_[c.body] != kCellsChanged;
  };
  remerged_.clear();
  auto fresh = fresh_covers_.cbegin();
  for (const Cover& old : covers_) {
    if (!kept(old)) continue;
    for (; fresh != fresh_covers_.cend() && merged_before(*fresh, old); ++fresh) remerged_.push_back(*fresh);
    remerged_.push_back(old);
  }
  remerged_.insert(remerged_.end(), fresh, fresh_covers_.cend());
  covers_.swap(remerged_);
  index_merged_covers();
}

void ImbCoupling::index_merged_covers() {
  for (BodyGeometry& g : geometry_) g.merged_at.resize(g.covers.size());
  cell_starts_.clear();
  cells_.clear();
  for (std::size_t k = 0; k < covers_.size(); ++k) {
    if (covers_[k].body != kStaticSolid)
      geometry_[covers_[k].body].merged_at[covers_[k].index_in_body] = static_cast<std::uint32_t>(k);
    if (k == 0 || covers_[k].cell != covers_[k - 1].cell) {
      cell_starts_.push_back(k);
      cells_.push_back(covers_[k].cell);
    }
  }
  cell_starts_.push_back(covers_.size());
  static_changed_ = false;
  ++generation_;
  refresh_fractions();
}

void ImbCoupling::refresh_fractions() {
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    double eps = 0.0;
    for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c)
      eps = std::min(1.0, eps + covers_[c].fraction);
    solid_fraction_[cells_[k]] = eps;
  }
}

void ImbCoupling::blend_solid_velocity(std::span<const SolidBody> bodies, std::span<double> ux,
                                       std::span<double> uy) const {
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const std::uint32_t cell = cells_[k];
    double sum = 0, vx = 0, vy = 0;
    for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) {
      sum += covers_[c].fraction;
      if (covers_[c].body == kStaticSolid) continue;  // at rest
      vx += covers_[c].fraction * bodies[covers_[c].body].vx;
      vy += covers_[c].fraction * bodies[covers_[c].body].vy;
    }
    const double eps = solid_fraction_[cell];
    ux[cell] = (1.0 - eps) * ux[cell] + eps * vx / sum;
    uy[cell] = (1.0 - eps) * uy[cell] + eps * vy / sum;
  }
}

void ImbCoupling::collide(const lbm::FluidSolver& fluid, std::span<const SolidBody> bodies,
                          std::vector<BodyLoad>& loads) const {
  const lbm::CoveredCells& covered = fluid.covered();
  const bool covered_here = covered_by_ == &fluid && covered_generation_ == generation_ &&
                            covered.size() == cells_.size() && mapped_motion_.size() == bodies.size();
  if (!covered_here)
    throw std::logic_error(
        "ImbCoupling::collide: the fluid does not hold these bodies' covered cells; call "
        "map(bodies, fluid) before its stream_collide()");
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Motion& m = mapped_motion_[b];
    const bool spin_counts = parameters_.solid_velocity == SolidVelocity::kWithRotation;
    if (m.vx != bodies[b].vx || m.vy != bodies[b].vy || (spin_counts && m.omega != bodies[b].omega))
      throw std::logic_error(
          "ImbCoupling::collide: a body's velocity changed after map(bodies, fluid); the fluid "
          "collided with the mapped one");
  }
  const double* const gained_x = covered.gained_x();
  const double* const gained_y = covered.gained_y();
  // The bodies take the opposite of what the fluid gained (Newton's third
  // law), shared by their fraction of the cell; summed per body in cover
  // order, so the loads do not depend on the thread count (bit-reproducible
  // runs and checkpoint restarts with any number of threads).
  loads.assign(bodies.size(), BodyLoad{});
  const std::size_t n = cells_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const bool one_cover = cell_starts_[k + 1] - cell_starts_[k] == 1;
    double covered_fraction = 0;
    if (!one_cover)
      for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) covered_fraction += covers_[c].fraction;
    for (std::size_t c = cell_starts_[k]; c < cell_starts_[k + 1]; ++c) {
      const Cover& cover = covers_[c];
      if (cover.body == kStaticSolid) continue;  // the wall takes its load
      const double share = one_cover ? 1.0 : cover.fraction / covered_fraction;
      const double fx = -gained_x[k] * share, fy = -gained_y[k] * share;
      BodyLoad& load = loads[cover.body];
      load.fx += fx;
      load.fy += fy;
      load.torque += cover.rx * fy - cover.ry * fx;
    }
  }
}

}  // namespace pf::imb
