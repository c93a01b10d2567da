// The fused pull stream-collide kernel (see fluid_solver.hpp).
#include "engine/lbm/fluid_solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/lbm/streaming.hpp"

namespace pf::lbm {

namespace {

// The lattice pass one stream_collide() makes (see StreamingScheme):
//   kPull:         reads `in` at the pull sources, writes `out` in place of each cell;
//   kAaNeighbour:  in == out in the post-collision layout; reads at the pull
//                  sources and leaves post-collision population opp(i) in the
//                  slot it read f_i from, which leaves the lattice holding the
//                  next step's streamed populations, each in its own cell,
//                  in the opposite direction's slot;
//   kAaLocal:      in == out in that streamed layout; reads f_i from the slot
//                  of opp(i) and writes population i to slot i of the same
//                  cell, back in the post-collision layout.
// In either AA pass a cell writes exactly the slots it read, so cells can be
// updated in any order and in parallel.
enum class PassKind { kPull, kAaNeighbour, kAaLocal };
struct LatticePass {
  PassKind kind;
  const LbmField* in;
  LbmField* out;
};

// Pointers such that population i arriving at column x is src[i][x] and its
// post-collision value goes to dst[i][x]: for every interior column
// (1 <= x <= nx - 2) of row y, or, for one seam column x, with x the offset
// (cell_pointers).
struct RowSources {
  const double* src[kQ];
  double* dst[kQ];
};

RowSources row_sources(const LatticePass& pass, BoundaryY boundary, int y) {
  RowSources rs{};
  const LbmField& in = *pass.in;
  LbmField& out = *pass.out;
  const int nx = in.nx(), ny = in.ny();
  const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(y) * nx;
  std::ptrdiff_t read_offset[kQ];
  int read_direction[kQ];
  for (int i = 0; i < kQ; ++i) {
    if (pass.kind == PassKind::kAaLocal) {
      read_direction[i] = kOpposite[i];
      read_offset[i] = row;
      continue;
    }
    // Column 1's source, shifted to column 0: no wrap in x for interior columns.
    const PullSource s = pull_source(nx, ny, boundary, i, 1, y);
    read_direction[i] = s.direction;
    read_offset[i] = static_cast<std::ptrdiff_t>(s.y) * nx + s.x - 1;
  }
  for (int i = 0; i < kQ; ++i) {
    rs.src[i] = in.direction(read_direction[i]) + read_offset[i];
    const int o = kOpposite[i];
    rs.dst[i] = pass.kind == PassKind::kAaNeighbour ? out.direction(read_direction[o]) + read_offset[o]
                                                    : out.direction(i) + row;
  }
  return rs;
}

// The same for one cell (x, y) of any column, offset so that element x is it.
RowSources cell_pointers(const LatticePass& pass, BoundaryY boundary, int x, int y) {
  RowSources cs{};
  const LbmField& in = *pass.in;
  LbmField& out = *pass.out;
  const std::ptrdiff_t cell = static_cast<std::ptrdiff_t>(in.index(x, y));
  std::size_t read_slot[kQ];
  for (int i = 0; i < kQ; ++i) {
    read_slot[i] = pass.kind == PassKind::kAaLocal ? kOpposite[i] * in.cells() + cell
                                                  : pull_source_slot(in, boundary, i, x, y);
  }
  for (int i = 0; i < kQ; ++i) {
    cs.src[i] = in.raw().data() + read_slot[i] - x;
    const std::size_t write_slot = pass.kind == PassKind::kAaNeighbour ? read_slot[kOpposite[i]]
                                                                       : i * in.cells() + cell;
    cs.dst[i] = out.raw().data() + write_slot - x;
  }
  return cs;
}

// What the kernel needs besides the lattice pass.
struct KernelInputs {
  BoundaryY boundary;
  const double* collided_base;  // what CapturedCells::collided_at() counts from
  const RowRelaxation* rows;
  double les_coefficient;  // 18 C_s^2
  double accel_x, accel_y;
  // Per-column wall-stress accelerations of the first and last rows (empty: none).
  std::span<const double> wall_ax_bottom, wall_ax_top;
};

// Per-row sums, reduced in a fixed order (see stream_collide_kernel).
struct RowSums {
  double mass = 0, mx = 0, my = 0, max_u2 = 0;
};

void record(CapturedCells& captured, std::size_t slot, const double (&streamed)[kQ],
            const CollidedCell& c, const RowSources& rs, int x, const double* collided_base) {
  for (int i = 0; i < kQ; ++i) captured.streamed(i)[slot] = streamed[i];
  for (int i = 0; i < kQ; ++i) captured.collided_at(i)[slot] = rs.dst[i] + x - collided_base;
  captured.rho()[slot] = c.rho;
  captured.ux()[slot] = c.ux;
  captured.uy()[slot] = c.uy;
  captured.tau()[slot] = c.tau;
}

// The LES's relaxation time of cells [x_begin, x_end) into tau[x - x_begin]
// and omega[x - x_begin]: the same moments, stress and closed form that
// collide_cell<kOp, true, ...> evaluates, as a loop of its own. Fused into the
// collision, the chain rho -> Pi -> two square roots -> 1/tau* holds up
// every population of the cell and the loop runs at the latency of that chain;
// alone, the loop is short enough for the core to overlap many cells.
template <bool kForce, bool kWallForce>
void les_relaxation_pass(const RowSources rs, int x_begin, int x_end, const RowRelaxation row,
                         const KernelInputs& k, const double* wall_ax, double* tau, double* omega) {
#pragma omp simd
  for (int x = x_begin; x < x_end; ++x) {
    double f[kQ];
    for (int i = 0; i < kQ; ++i) f[i] = rs.src[i][x];
    const double cell_ax = kWallForce ? k.accel_x + wall_ax[x] : k.accel_x;
    const bool forced = kForce || kWallForce;
    const CellMoments m = cell_moments(f, forced ? cell_ax : 0.0, forced ? k.accel_y : 0.0);
    const LesRelaxation les = smagorinsky_relaxation(row, k.les_coefficient, stress_neq(f, m), m.inv_rho);
    tau[x - x_begin] = les.tau;
    omega[x - x_begin] = les.omega;
  }
}

// Columns [x_begin, x_end) of one row: a run of the interior (unit-stride
// sources, row_sources) or one seam cell (cell_pointers), by the same code so
// that every cell's arithmetic is compiled alike. With kLes each cell relaxes
// with its own (tau*, omega) from les_relaxation_pass, otherwise with the row's.
// With kCapture the cells are captured slots first_slot, first_slot + 1, ...;
// with kWallForce each cell adds its column's wall acceleration wall_ax[x].
template <CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce, bool kCapture>
void collide_span(const RowSources rs, int x_begin, int x_end, double row_tau, double row_omega,
                  const double* cell_tau, const double* cell_omega, const KernelInputs& k,
                  const double* wall_ax, CapturedCells* captured, std::size_t first_slot,
                  RowSums& sums) {
  double mass = 0, mx = 0, my = 0, max_u2 = 0;
#pragma omp simd reduction(+ : mass, mx, my) reduction(max : max_u2)
  for (int x = x_begin; x < x_end; ++x) {
    double f[kQ];
    for (int i = 0; i < kQ; ++i) f[i] = rs.src[i][x];
    double streamed[kQ];
    if constexpr (kCapture)
      for (int i = 0; i < kQ; ++i) streamed[i] = f[i];
    const double cell_ax = kWallForce ? k.accel_x + wall_ax[x] : k.accel_x;
    // Scalars, not a RowRelaxation copied per cell: GCC does not vectorize the copy.
    const double tau = kLes ? cell_tau[x - x_begin] : row_tau;
    const double omega = kLes ? cell_omega[x - x_begin] : row_omega;
    const CollidedCell c = collide_cell<kOp, false, kForce || kWallForce>(
        f, RowRelaxation{tau, omega}, 0.0, cell_ax, k.accel_y);
    for (int i = 0; i < kQ; ++i) rs.dst[i][x] = f[i];
    if constexpr (kCapture)
      record(*captured, first_slot + (x - x_begin), streamed, c, rs, x, k.collided_base);
    mass += c.rho;
    mx += c.rho * c.ux;
    my += c.rho * c.uy;
    max_u2 = std::max(max_u2, c.ux * c.ux + c.uy * c.uy);
  }
  sums.mass += mass;
  sums.mx += mx;
  sums.my += my;
  sums.max_u2 = std::max(sums.max_u2, max_u2);
}

// Cells per LES pass: its (tau*, omega) buffers and the populations it
// read stay in L1 for the collision that follows.
constexpr int kLesChunk = 256;

template <CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce, bool kCapture>
void collide_interior(const RowSources rs, int x_begin, int x_end, const RowRelaxation& row,
                      const KernelInputs& k, const double* wall_ax, CapturedCells* captured,
                      std::size_t first_slot, RowSums& sums) {
  if constexpr (!kLes) {
    collide_span<kOp, false, kForce, kWallForce, kCapture>(rs, x_begin, x_end, row.tau0, row.omega0,
                                                           nullptr, nullptr, k, wall_ax, captured,
                                                           first_slot, sums);
  } else {
    alignas(64) double tau[kLesChunk], omega[kLesChunk];
    for (int begin = x_begin; begin < x_end; begin += kLesChunk) {
      const int end = std::min(x_end, begin + kLesChunk);
      les_relaxation_pass<kForce, kWallForce>(rs, begin, end, row, k, wall_ax, tau, omega);
      collide_span<kOp, true, kForce, kWallForce, kCapture>(rs, begin, end, row.tau0, row.omega0,
                                                            tau, omega, k,
                                                            wall_ax, captured,
                                                            first_slot + (begin - x_begin), sums);
    }
  }
}

// The slot of seam column x among this row's runs, or kNotCaptured.
constexpr std::size_t kNotCaptured = static_cast<std::size_t>(-1);
std::size_t seam_slot(std::span<const CapturedCells::Run> runs, int x) {
  for (const CapturedCells::Run& r : runs)
    if (r.x_begin <= x && x < r.x_end) return r.first_slot + (x - r.x_begin);
  return kNotCaptured;
}

// One row: the two seam columns (which wrap periodically), then the
// unit-stride interior, whose captured runs are collided with their state recorded.
template <CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce>
FluidStepTotals stream_collide_row(const LatticePass& pass, const KernelInputs& k,
                                   CapturedCells& captured, int y, const double* wall_ax) {
  const int nx = pass.in->nx();
  const RowSources rs = row_sources(pass, k.boundary, y);
  const RowRelaxation& row = k.rows[y];
  const std::span<const CapturedCells::Run> runs = captured.row_runs(y);
  RowSums sums;
  for (int x : {0, nx - 1}) {
    const RowSources cs = cell_pointers(pass, k.boundary, x, y);
    if (const std::size_t slot = runs.empty() ? kNotCaptured : seam_slot(runs, x);
        slot != kNotCaptured) {
      collide_interior<kOp, kLes, kForce, kWallForce, true>(cs, x, x + 1, row, k, wall_ax,
                                                            &captured, slot, sums);
    } else {
      collide_interior<kOp, kLes, kForce, kWallForce, false>(cs, x, x + 1, row, k, wall_ax,
                                                             nullptr, 0, sums);
    }
  }
  int x = 1;
  for (const CapturedCells::Run& r : runs) {
    const int begin = std::max(r.x_begin, 1), end = std::min(r.x_end, nx - 1);
    if (begin >= end) continue;
    collide_interior<kOp, kLes, kForce, kWallForce, false>(rs, x, begin, row, k, wall_ax, nullptr,
                                                           0, sums);
    collide_interior<kOp, kLes, kForce, kWallForce, true>(rs, begin, end, row, k, wall_ax,
                                                          &captured,
                                                          r.first_slot + (begin - r.x_begin), sums);
    x = end;
  }
  collide_interior<kOp, kLes, kForce, kWallForce, false>(rs, x, nx - 1, row, k, wall_ax, nullptr,
                                                         0, sums);
  return {sums.mass, sums.mx, sums.my, sums.max_u2};
}

// Totals are reduced per row, then over rows in order: the sums do not depend
// on the thread count, so a run is bit-reproducible with any number of threads.
template <CollisionOperator kOp, bool kLes, bool kForce>
FluidStepTotals stream_collide_kernel(const LatticePass& pass, const KernelInputs& k,
                                      CapturedCells& captured,
                                      std::vector<FluidStepTotals>& rows) {
  const int ny = pass.in->ny();
  rows.resize(ny);
#pragma omp parallel for schedule(static)
  for (int y = 0; y < ny; ++y) {
    const std::span<const double> wall =
        y == 0 ? k.wall_ax_bottom : (y == ny - 1 ? k.wall_ax_top : std::span<const double>{});
    rows[y] = wall.empty()
                  ? stream_collide_row<kOp, kLes, kForce, false>(pass, k, captured, y, nullptr)
                  : stream_collide_row<kOp, kLes, kForce, true>(pass, k, captured, y, wall.data());
  }
  FluidStepTotals total;
  for (const FluidStepTotals& r : rows) {
    total.mass += r.mass;
    total.momentum_x += r.momentum_x;
    total.momentum_y += r.momentum_y;
    total.max_speed2 = std::max(total.max_speed2, r.max_speed2);
  }
  return total;
}

template <CollisionOperator kOp, bool kLes>
FluidStepTotals dispatch_force(const LatticePass& pass, const KernelInputs& k,
                               CapturedCells& captured, std::vector<FluidStepTotals>& rows) {
  if (k.accel_x != 0.0 || k.accel_y != 0.0)
    return stream_collide_kernel<kOp, kLes, true>(pass, k, captured, rows);
  return stream_collide_kernel<kOp, kLes, false>(pass, k, captured, rows);
}

template <CollisionOperator kOp>
FluidStepTotals dispatch_les(const LatticePass& pass, const KernelInputs& k, bool les,
                             CapturedCells& captured, std::vector<FluidStepTotals>& rows) {
  if (les) return dispatch_force<kOp, true>(pass, k, captured, rows);
  return dispatch_force<kOp, false>(pass, k, captured, rows);
}

}  // namespace

FluidSolver::FluidSolver(int nx, int ny, const CollisionParameters& collision,
                         BoundaryY boundary, StreamingScheme streaming)
    : collision_(collision),
      boundary_(boundary),
      streaming_(streaming),
      lattice_(nx, ny),
      row_tau0_(ny, collision.tau0),
      rows_(ny, RowRelaxation{collision.tau0, 1.0 / collision.tau0}) {
  if (!(collision.tau0 > 0.5)) throw std::invalid_argument("FluidSolver: tau0 must exceed 1/2");
  if (collision.smagorinsky_constant < 0)
    throw std::invalid_argument("FluidSolver: the Smagorinsky constant must be >= 0");
  if (streaming_ == StreamingScheme::kPull) next_ = LbmField(nx, ny);
  set_captured_cells({});
}

void FluidSolver::set_row_relaxation(std::span<const double> tau0) {
  if (tau0.size() != row_tau0_.size())
    throw std::invalid_argument("FluidSolver::set_row_relaxation: one relaxation time per row expected");
  for (double t : tau0) {
    if (!(t > 0.5)) throw std::invalid_argument("FluidSolver::set_row_relaxation: tau must exceed 1/2");
  }
  std::copy(tau0.begin(), tau0.end(), row_tau0_.begin());
  for (std::size_t y = 0; y < row_tau0_.size(); ++y) rows_[y] = {row_tau0_[y], 1.0 / row_tau0_[y]};
}

void FluidSolver::set_body_acceleration(double gx, double gy) {
  accel_x_ = gx;
  accel_y_ = gy;
}

void FluidSolver::initialize_equilibrium(std::span<const double> rho, std::span<const double> ux,
                                         std::span<const double> uy) {
  const std::size_t n = lattice_.cells();
  if (rho.size() != n || ux.size() != n || uy.size() != n)
    throw std::invalid_argument("FluidSolver::initialize_equilibrium: field size mismatch");
  for (int i = 0; i < kQ; ++i) {
    double* f = lattice_.direction(i);
    for (std::size_t c = 0; c < n; ++c) f[c] = equilibrium(i, rho[c], ux[c], uy[c]);
  }
  streamed_in_place_ = false;
}

FluidStepTotals FluidSolver::stream_collide() {
  LatticePass pass{PassKind::kPull, &lattice_, &next_};
  if (streaming_ == StreamingScheme::kAa)
    pass = {streamed_in_place_ ? PassKind::kAaLocal : PassKind::kAaNeighbour, &lattice_, &lattice_};
  collided_base_ = pass.out->raw().data();
  const double cs = collision_.smagorinsky_constant;
  const KernelInputs k{boundary_,   collided_base_, rows_.data(), 18.0 * cs * cs, accel_x_,
                       accel_y_,    wall_ax_bottom_, wall_ax_top_};
  const bool les = cs != 0.0;
  if (collision_.op == CollisionOperator::kRegularized)
    return dispatch_les<CollisionOperator::kRegularized>(pass, k, les, captured_, row_totals_);
  return dispatch_les<CollisionOperator::kBgk>(pass, k, les, captured_, row_totals_);
}

void FluidSolver::finish_step() {
  if (streaming_ == StreamingScheme::kPull) {
    lattice_.raw().swap(next_.raw());
  } else {
    streamed_in_place_ = !streamed_in_place_;
  }
  collided_base_ = nullptr;
}

void FluidSolver::streamed_populations(int x, int y, double (&f)[kQ]) const {
  if (!streamed_in_place_) {
    gather_cell(lattice_, boundary_, x, y, f);
    return;
  }
  for (int i = 0; i < kQ; ++i) f[i] = lattice_.at(kOpposite[i], x, y);
}

std::span<const double> FluidSolver::post_collision_populations(std::vector<double>& scratch) const {
  if (!streamed_in_place_) return lattice_.raw();
  // f_i(x, y) came from the post-collision population at its pull source.
  scratch.resize(lattice_.raw().size());
  for (int y = 0; y < ny(); ++y) {
    for (int x = 0; x < nx(); ++x) {
      for (int i = 0; i < kQ; ++i)
        scratch[pull_source_slot(lattice_, boundary_, i, x, y)] = lattice_.at(kOpposite[i], x, y);
    }
  }
  return scratch;
}

std::vector<double> FluidSolver::post_collision_populations() const {
  std::vector<double> scratch;
  const std::span<const double> p = post_collision_populations(scratch);
  return {p.begin(), p.end()};
}

void FluidSolver::restore_post_collision_populations(std::vector<double> populations) {
  if (populations.size() != lattice_.raw().size())
    throw std::invalid_argument("FluidSolver::restore_post_collision_populations: " +
                                std::to_string(populations.size()) + " populations for " +
                                std::to_string(lattice_.raw().size()));
  lattice_.raw() = std::move(populations);
  streamed_in_place_ = false;
}

void FluidSolver::set_wall_acceleration(std::span<const double> bottom,
                                        std::span<const double> top) {
  if (boundary_ != BoundaryY::kSlipWalls)
    throw std::invalid_argument("FluidSolver::set_wall_acceleration: only slip walls take a wall stress");
  const std::size_t nx = static_cast<std::size_t>(lattice_.nx());
  if (bottom.size() != nx || top.size() != nx)
    throw std::invalid_argument("FluidSolver::set_wall_acceleration: one value per column expected");
  wall_ax_bottom_.assign(bottom.begin(), bottom.end());
  wall_ax_top_.assign(top.begin(), top.end());
}

double FluidSolver::acceleration_x_at(int x, int y) const {
  if (y == 0 && !wall_ax_bottom_.empty()) return accel_x_ + wall_ax_bottom_[x];
  if (y == lattice_.ny() - 1 && !wall_ax_top_.empty()) return accel_x_ + wall_ax_top_[x];
  return accel_x_;
}

FluidStepTotals FluidSolver::step() {
  const FluidStepTotals totals = stream_collide();
  finish_step();
  return totals;
}

void FluidSolver::streamed_row_velocity_x(int y, std::vector<double>& ux) const {
  ux.resize(lattice_.nx());
  for (int x = 0; x < lattice_.nx(); ++x) {
    double f[kQ];
    streamed_populations(x, y, f);
    ux[x] = cell_moments(f, accel_x_, accel_y_).ux;
  }
}

void FluidSolver::compute_macroscopic(MacroscopicFields& out) const {
  const std::size_t n = lattice_.cells();
  out.rho.resize(n);
  out.ux.resize(n);
  out.uy.resize(n);
  const int nx = lattice_.nx();
  const int ny = lattice_.ny();
#pragma omp parallel for schedule(static)
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      double f[kQ];
      streamed_populations(x, y, f);
      const CellMoments m = cell_moments(f, acceleration_x_at(x, y), accel_y_);
      const std::size_t c = lattice_.index(x, y);
      out.rho[c] = m.rho;
      out.ux[c] = m.ux;
      out.uy[c] = m.uy;
    }
  }
}

}  // namespace pf::lbm
