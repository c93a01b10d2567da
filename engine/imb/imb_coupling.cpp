// Immersed moving boundary coupling (see imb_coupling.hpp).
#include "engine/imb/imb_coupling.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/imb/circle_cell_area.hpp"
#include "engine/lbm/streaming.hpp"

namespace pf::imb {

namespace {

// The squared distances from a circle's centre coordinate c to the farthest
// and nearest points of the grid interval [i, i + 1]: a cell lies inside the
// circle when its farthest point does, outside when its nearest point does,
// and is cut by it otherwise. Per column and per row, not per cell.
struct IntervalReach {
  double far2, near2;
};
IntervalReach interval_reach(int i, double c) {
  const double d0 = i - c, d1 = i + 1 - c;
  const double near = d0 > 0 ? d0 : (d1 < 0 ? d1 : 0.0);
  return {std::max(d0 * d0, d1 * d1), near * near};
}

template <class Cover>
bool same_cells(const std::vector<Cover>& a, const std::vector<Cover>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].cell != b[k].cell) return false;
  return true;
}

enum BodyChange : char { kUnmoved = 0, kMovedWithinItsCells = 1, kCellsChanged = 2 };

// Sorted and without repeats.
void sort_unique(std::vector<std::uint32_t>& cells) {
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

// visit(b) for bodies b = 0 .. n - 1, which must be independent: on the threads of a parallel
// loop for a large set, and for a small one or on one thread on the calling thread without
// entering a parallel region at all (an `if` clause still starts one, which costs the few
// saltating beads' map a measurable share: bench/README.md, 2026-12-18).
template <class Visit>
void for_each_body(std::size_t n, Visit&& visit) {
  if (ImbCoupling::traces_in_parallel(n) && omp_get_max_threads() > 1) {
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < n; ++b) visit(b);
  } else {
    for (std::size_t b = 0; b < n; ++b) visit(b);
  }
}

}  // namespace

ImbCoupling::ImbCoupling(int nx, int ny, const ImbParameters& parameters, lbm::BoundaryY boundary)
    : nx_(nx),
      ny_(ny),
      parameters_(parameters),
      boundary_(boundary),
      cover_count_(static_cast<std::size_t>(nx) * ny, 0),
      slot_of_(static_cast<std::size_t>(nx) * ny, kNoSlot),
      solid_fraction_(static_cast<std::size_t>(nx) * ny, 0.0) {}

void ImbCoupling::set_static_solid(std::span<const std::uint32_t> cells) {
  // Checked first: a refused list leaves the previous static solid as it was.
  for (const std::uint32_t cell : cells)
    if (cell >= solid_fraction_.size()) throw std::out_of_range("static solid cell off the lattice");
  static_cells_.assign(cells.begin(), cells.end());
  sort_unique(static_cells_);
  static_changed_ = true;
}

void ImbCoupling::trace_body(const SolidBody& body, std::vector<Cover>& covers) const {
  covers.clear();
  const int i0 = static_cast<int>(std::floor(body.x - body.radius));
  const int i1 = static_cast<int>(std::floor(body.x + body.radius));
  // Walls clip a body at the bottom and top rows; a lattice periodic in y wraps it, as x does.
  const bool periodic_y = !lbm::has_walls(boundary_);
  const int j0_unclipped = static_cast<int>(std::floor(body.y - body.radius));
  const int j1_unclipped = static_cast<int>(std::floor(body.y + body.radius));
  const int j0 = periodic_y ? j0_unclipped : std::max(0, j0_unclipped);
  const int j1 = periodic_y ? j1_unclipped : std::min(ny_ - 1, j1_unclipped);
  if (j1 < j0) return;
  const CircleQuadrants quadrants(body.radius);
  // The calling thread's grid lines and the quadrant areas at the grid's
  // corners, each computed once (a cut cell shares two corners with each of
  // its neighbours in the ring): a bed traces hundreds of bodies a step. All
  // the box's corners, in one SIMD loop per row: for a bed's small rings that
  // is cheaper than only the cut cells' corners behind a test each
  // (bench/disk_map_bench).
  thread_local std::vector<CircleQuadrants::VerticalLine> columns;
  thread_local std::vector<CircleQuadrants::HorizontalLine> rows;
  thread_local std::vector<double> corners;
  const int width = i1 - i0 + 2;
  columns.resize(width);
  rows.resize(j1 - j0 + 2);
  corners.resize(static_cast<std::size_t>(width) * rows.size());
  for (int i = i0; i <= i1 + 1; ++i) columns[i - i0] = quadrants.vertical(i - body.x);
  for (int j = j0; j <= j1 + 1; ++j) rows[j - j0] = quadrants.horizontal(j - body.y);
  for (std::size_t cj = 0; cj < rows.size(); ++cj) {
    const CircleQuadrants::HorizontalLine row = rows[cj];
    double* const row_corners = corners.data() + cj * width;
    const CircleQuadrants::VerticalLine* const lines = columns.data();
#pragma omp simd
    for (int ci = 0; ci < width; ++ci) row_corners[ci] = quadrants.quadrant(lines[ci], row);
  }
  const auto corner = [&](int ci, int cj) { return corners[static_cast<std::size_t>(cj) * width + ci]; };
  thread_local std::vector<IntervalReach> column_reach;
  column_reach.resize(width - 1);
  for (int i = i0; i <= i1; ++i) column_reach[i - i0] = interval_reach(i, body.x);
  const double r2 = body.radius * body.radius;
  // Column i's periodic image, stepped along instead of a division per cell.
  const int first_column = ((i0 % nx_) + nx_) % nx_;
  for (int j = j0; j <= j1; ++j) {
    const IntervalReach row = interval_reach(j, body.y);
    const int wrapped_row = periodic_y ? ((j % ny_) + ny_) % ny_ : j;
    int wrapped = first_column;
    for (int i = i0; i <= i1; ++i, wrapped = wrapped + 1 == nx_ ? 0 : wrapped + 1) {
      const IntervalReach& column = column_reach[i - i0];
      const bool inside = column.far2 + row.far2 <= r2;
      if (!inside && column.near2 + row.near2 >= r2) continue;
      const int ci = i - i0, cj = j - j0;
      const double area =
          inside
              ? 1.0
              : CircleQuadrants::rectangle(corner(ci, cj), corner(ci + 1, cj), corner(ci, cj + 1),
                                           corner(ci + 1, cj + 1), 1.0);
      if (area <= 0.0) continue;
      const std::uint32_t cell = static_cast<std::uint32_t>(wrapped_row) * nx_ + wrapped;
      covers.push_back({cell, area, i + 0.5 - body.x, j + 0.5 - body.y});
    }
  }
  // Across a periodic seam the wrapped cells come out of order.
  if (i0 < 0 || i1 >= nx_ || j0 < 0 || j1 >= ny_)
    std::stable_sort(covers.begin(), covers.end(), [](const Cover& a, const Cover& b) { return a.cell < b.cell; });
}

bool ImbCoupling::update_geometry(std::span<const SolidBody> bodies) {
  const std::size_t n = bodies.size();
  const bool new_set = geometry_.size() != n;
  if (new_set) geometry_.assign(n, BodyGeometry{});
  traced_.resize(n);
  cells_changed_.assign(n, kUnmoved);
  // Each moved body is traced on its own (the ring's areas are the cost), in
  // parallel for large sets: the same result for any thread count.
  const double remap_distance2 = parameters_.remap_distance * parameters_.remap_distance;
  for_each_body(n, [&](std::size_t b) {
    BodyGeometry& g = geometry_[b];
    const SolidBody& body = bodies[b];
    if (g.mapped && g.radius == body.radius) {
      const double dx = body.x - g.x, dy = body.y - g.y;
      if (dx == 0.0 && dy == 0.0) return;
      if (dx * dx + dy * dy < remap_distance2) return;  // the geometry lags by less than that
    }
    trace_body(body, traced_[b]);
    const bool same = g.mapped && same_cells(g.covers, traced_[b]);
    cells_changed_[b] = same ? kMovedWithinItsCells : kCellsChanged;
    g.covers.swap(traced_[b]);
    g.x = body.x;
    g.y = body.y;
    g.radius = body.radius;
    g.mapped = true;
  });
  if (new_set || static_changed_) {
    rebuild_covered_cells();
  } else if (std::find(cells_changed_.begin(), cells_changed_.end(), kCellsChanged) != cells_changed_.end()) {
    update_covered_cells();
  } else if (std::find(cells_changed_.begin(), cells_changed_.end(), kMovedWithinItsCells) ==
             cells_changed_.end()) {
    return false;  // nothing moved
  }
  return true;
}

void ImbCoupling::map(std::span<const SolidBody> bodies) {
  if (update_geometry(bodies)) write_cells(bodies, nullptr);
}

void ImbCoupling::rebuild_covered_cells() {
  for (const std::uint32_t cell : cells_) {
    cover_count_[cell] = 0;
    slot_of_[cell] = kNoSlot;
    solid_fraction_[cell] = 0.0;
  }
  cells_.assign(static_cells_.begin(), static_cells_.end());
  for (const std::uint32_t cell : static_cells_) ++cover_count_[cell];
  for (const BodyGeometry& g : geometry_)
    for (const Cover& c : g.covers) {
      ++cover_count_[c.cell];
      cells_.push_back(c.cell);
    }
  sort_unique(cells_);
  for (std::size_t k = 0; k < cells_.size(); ++k) slot_of_[cells_[k]] = static_cast<std::uint32_t>(k);
  static_changed_ = false;
  ++generation_;
  collect_shared_slots();
}

// A bed's bodies cross cell boundaries a few at a time: only the cells that gained their first
// cover or lost their last are edited into the list, in one pass that also renumbers the slots.
void ImbCoupling::update_covered_cells() {
  entering_.clear();
  leaving_.clear();
  bool sharing_changed = false;  // a cell gained or lost a second cover
  for (std::size_t b = 0; b < geometry_.size(); ++b) {
    if (cells_changed_[b] != kCellsChanged) continue;
    for (const Cover& c : traced_[b]) sharing_changed |= --cover_count_[c.cell] == 1;
    for (const Cover& c : geometry_[b].covers) sharing_changed |= ++cover_count_[c.cell] == 2;
  }
  for (std::size_t b = 0; b < geometry_.size(); ++b) {
    if (cells_changed_[b] != kCellsChanged) continue;
    for (const Cover& c : traced_[b])
      if (cover_count_[c.cell] == 0) leaving_.push_back(c.cell);
    for (const Cover& c : geometry_[b].covers)
      if (slot_of_[c.cell] == kNoSlot) entering_.push_back(c.cell);
  }
  if (!entering_.empty() || !leaving_.empty()) {
    renumber_covered_cells();
    collect_shared_slots();  // slots renumbered
  } else if (sharing_changed) {
    collect_shared_slots();
  }
}

void ImbCoupling::renumber_covered_cells() {
  sort_unique(entering_);
  sort_unique(leaving_);
  for (const std::uint32_t cell : leaving_) {
    slot_of_[cell] = kNoSlot;
    solid_fraction_[cell] = 0.0;
  }
  // Every kept cell in order, the entering ones between them.
  edited_cells_.clear();
  auto enter = entering_.cbegin();
  auto leave = leaving_.cbegin();
  for (const std::uint32_t cell : cells_) {
    if (leave != leaving_.cend() && *leave == cell) {
      ++leave;
      continue;
    }
    for (; enter != entering_.cend() && *enter < cell; ++enter) edited_cells_.push_back(*enter);
    edited_cells_.push_back(cell);
  }
  edited_cells_.insert(edited_cells_.end(), enter, entering_.cend());
  cells_.swap(edited_cells_);
  for (std::size_t k = 0; k < cells_.size(); ++k) slot_of_[cells_[k]] = static_cast<std::uint32_t>(k);
  ++generation_;
}

std::vector<TracedPosition> ImbCoupling::traced_positions() const {
  std::vector<TracedPosition> positions;
  positions.reserve(geometry_.size());
  for (const BodyGeometry& g : geometry_) positions.push_back({g.x, g.y});
  return positions;
}

void ImbCoupling::restore_traces(std::span<const SolidBody> bodies_at_traces,
                                 lbm::FluidSolver& fluid) {
  geometry_.clear();  // a new set: every body traced, the covered list rebuilt
  map(bodies_at_traces, fluid);
}

void ImbCoupling::collect_shared_slots() {
  shared_slots_.clear();
  for (std::size_t k = 0; k < cells_.size(); ++k)
    if (cover_count_[cells_[k]] > 1) shared_slots_.push_back(static_cast<std::uint32_t>(k));
}

// One pass over the covers. A cell of one cover (all but a few) takes that cover's fraction and
// surface velocity as they are; a shared cell sums the static solid and then the bodies in index
// order, whatever the history of moves, and its velocity is the fraction-weighted mean.
void ImbCoupling::write_cells(std::span<const SolidBody> bodies, lbm::CoveredCells* fluid_cells) {
  covered_fraction_.resize(cells_.size());
  double* const fraction = fluid_cells ? fluid_cells->solid_fraction() : nullptr;
  double* const velocity_x = fluid_cells ? fluid_cells->solid_velocity_x() : nullptr;
  double* const velocity_y = fluid_cells ? fluid_cells->solid_velocity_y() : nullptr;
  for (const std::uint32_t k : shared_slots_) {
    solid_fraction_[cells_[k]] = 0.0;
    covered_fraction_[k] = 0.0;
    if (fluid_cells) velocity_x[k] = velocity_y[k] = 0.0;
  }
  for (const std::uint32_t cell : static_cells_) {
    const std::uint32_t k = slot_of_[cell];
    if (cover_count_[cell] == 1) {
      solid_fraction_[cell] = 1.0;
      covered_fraction_[k] = 1.0;
      if (fluid_cells) {
        fraction[k] = 1.0;
        velocity_x[k] = velocity_y[k] = 0.0;  // the static solid is at rest
      }
    } else {
      solid_fraction_[cell] = std::min(1.0, solid_fraction_[cell] + 1.0);
      covered_fraction_[k] += 1.0;
    }
  }
  const bool with_rotation = parameters_.solid_velocity == SolidVelocity::kWithRotation;
  for (std::size_t b = 0; b < geometry_.size(); ++b) {
    const SolidBody& body = bodies[b];
    for (const Cover& c : geometry_[b].covers) {
      const std::uint32_t k = slot(c);
      double vx = body.vx, vy = body.vy;
      if (with_rotation) {
        vx -= body.omega * c.ry;
        vy += body.omega * c.rx;
      }
      if (cover_count_[c.cell] == 1) {
        solid_fraction_[c.cell] = std::min(1.0, c.fraction);
        covered_fraction_[k] = c.fraction;
        if (fluid_cells) {
          fraction[k] = solid_fraction_[c.cell];
          velocity_x[k] = vx;
          velocity_y[k] = vy;
        }
      } else {
        solid_fraction_[c.cell] = std::min(1.0, solid_fraction_[c.cell] + c.fraction);
        covered_fraction_[k] += c.fraction;
        if (fluid_cells) {
          velocity_x[k] += c.fraction * vx;
          velocity_y[k] += c.fraction * vy;
        }
      }
    }
  }
  if (!fluid_cells) return;
  for (const std::uint32_t k : shared_slots_) {
    fraction[k] = solid_fraction_[cells_[k]];
    const double inv_covered = 1.0 / covered_fraction_[k];
    velocity_x[k] *= inv_covered;
    velocity_y[k] *= inv_covered;
  }
}

void ImbCoupling::map(std::span<const SolidBody> bodies, lbm::FluidSolver& fluid) {
  update_geometry(bodies);
  if (covered_by_ != &fluid || covered_generation_ != generation_ ||
      fluid.covered().size() != cells_.size()) {
    fluid.set_covered_cells(cells_, lbm::CoveredCells::Inputs::kWrittenByCaller);
    covered_by_ = &fluid;
    covered_generation_ = generation_;
  }
  lbm::CoveredCells& covered = fluid.covered();
  covered.set_weighting(parameters_.weighting);
  write_cells(bodies, &covered);
  mapped_motion_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b)
    mapped_motion_[b] = {bodies[b].vx, bodies[b].vy, bodies[b].omega};
}

void ImbCoupling::blend_solid_velocity(std::span<const SolidBody> bodies, std::span<double> ux,
                                       std::span<double> uy) const {
  std::vector<double> vx(cells_.size(), 0.0), vy(cells_.size(), 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (const Cover& c : geometry_[b].covers) {
      vx[slot(c)] += c.fraction * bodies[b].vx;
      vy[slot(c)] += c.fraction * bodies[b].vy;
    }
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const std::uint32_t cell = cells_[k];
    const double eps = solid_fraction_[cell];
    ux[cell] = (1.0 - eps) * ux[cell] + eps * vx[k] / covered_fraction_[k];
    uy[cell] = (1.0 - eps) * uy[cell] + eps * vy[k] / covered_fraction_[k];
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
  // law), shared by their fraction of the cell; summed per body in its cells'
  // order, so the loads do not depend on the thread count (bit-reproducible
  // runs and checkpoint restarts with any number of threads).
  loads.assign(bodies.size(), BodyLoad{});
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    BodyLoad& load = loads[b];
    for (const Cover& c : geometry_[b].covers) {
      const std::uint32_t k = slot(c);
      const double share = cover_count_[c.cell] == 1 ? 1.0 : c.fraction / covered_fraction_[k];
      const double fx = -gained_x[k] * share, fy = -gained_y[k] * share;
      load.fx += fx;
      load.fy += fy;
      load.torque += c.rx * fy - c.ry * fx;
    }
  }
}

}  // namespace pf::imb
