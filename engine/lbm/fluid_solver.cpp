// The fused pull stream-collide kernel (see fluid_solver.hpp).
#include "engine/lbm/fluid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <stdexcept>
#include <string>

#include "engine/lbm/les_pass.hpp"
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
// Real is the storage type (double, or float holding f_i - w_i).
enum class PassKind { kPull, kAaNeighbour, kAaLocal };
template <class Real>
struct LatticePass {
  PassKind kind;
  const BasicLbmField<Real>* in;
  BasicLbmField<Real>* out;
};

// Pointers such that population i arriving at column x is src[i][x] and its
// post-collision value goes to dst[i][x]: for every interior column
// (1 <= x <= nx - 2) of row y, or, for one seam column x, with x the offset
// (cell_pointers).
template <class Real>
struct RowSources {
  const Real* src[kQ];
  Real* dst[kQ];
};

template <class Real>
RowSources<Real> row_sources(const LatticePass<Real>& pass, BoundaryY boundary, int y) {
  RowSources<Real> rs{};
  const BasicLbmField<Real>& in = *pass.in;
  BasicLbmField<Real>& out = *pass.out;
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
template <class Real>
RowSources<Real> cell_pointers(const LatticePass<Real>& pass, BoundaryY boundary, int x, int y) {
  RowSources<Real> cs{};
  const BasicLbmField<Real>& in = *pass.in;
  BasicLbmField<Real>& out = *pass.out;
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
template <class Real>
struct KernelInputs {
  BoundaryY boundary;
  const Real* collided_base;  // what CapturedCells::collided_at() counts from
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

// The state a captured cell hands out: streamed[i][x], rho[x], ... for the
// columns x of one capture span of a row (see stream_collide_row).
inline constexpr int kRowCaptureFields = kQ + 4;
struct RowCapture {
  double* streamed[kQ];  // streamed[i][x]
  double* rho;
  double* ux;
  double* uy;
  double* tau;
};

// The calling thread's capture for rows of nx columns: scratch that lives
// with the thread, so that no solver state depends on the thread count.
inline RowCapture row_capture(int nx) {
  thread_local std::vector<double> storage;
  storage.resize(static_cast<std::size_t>(kRowCaptureFields) * nx);
  double* const scratch = storage.data();
  RowCapture rc{};
  for (int i = 0; i < kQ; ++i) rc.streamed[i] = scratch + static_cast<std::ptrdiff_t>(i) * nx;
  rc.rho = scratch + static_cast<std::ptrdiff_t>(kQ) * nx;
  rc.ux = rc.rho + nx;
  rc.uy = rc.ux + nx;
  rc.tau = rc.uy + nx;
  return rc;
}

// A capture that writes run r's cells straight into their slots: column x of
// the run is slot r.first_slot + (x - r.x_begin).
inline RowCapture slot_capture(CapturedCells& captured, const CapturedCells::Run& r) {
  const std::ptrdiff_t shift = static_cast<std::ptrdiff_t>(r.first_slot) - r.x_begin;
  RowCapture rc{};
  for (int i = 0; i < kQ; ++i) rc.streamed[i] = captured.streamed(i) + shift;
  rc.rho = captured.rho() + shift;
  rc.ux = captured.ux() + shift;
  rc.uy = captured.uy() + shift;
  rc.tau = captured.tau() + shift;
  return rc;
}

// Where columns [x_begin, x_end) of a run, collided through rs, left their
// populations (CapturedCells::collided_at), from slot first_slot on.
template <class Real>
void record_collided_at(CapturedCells& captured, std::size_t first_slot, const RowSources<Real>& rs,
                        int x_begin, int x_end, const Real* collided_base) {
  for (int i = 0; i < kQ; ++i) {
    std::int64_t* const at = captured.collided_at(i) + first_slot - x_begin;
    const std::int64_t start = rs.dst[i] - collided_base;
    for (int x = x_begin; x < x_end; ++x) at[x] = start + x;
  }
}

// Columns [x_begin, x_end) of a scratch capture into slots from first_slot on.
inline void copy_captured(CapturedCells& captured, std::size_t first_slot, const RowCapture& rc,
                          int x_begin, int x_end) {
  const RowCapture to = slot_capture(captured, {x_begin, x_end, first_slot});
  for (int x = x_begin; x < x_end; ++x) {
    for (int i = 0; i < kQ; ++i) to.streamed[i][x] = rc.streamed[i][x];
    to.rho[x] = rc.rho[x];
    to.ux[x] = rc.ux[x];
    to.uy[x] = rc.uy[x];
    to.tau[x] = rc.tau[x];
  }
}

// The relaxation of every cell of a run of at most kLesChunk cells
// (CellRelaxation, les_pass.hpp), member by member: cell x - x_begin of
// the run is element x - x_begin of each array.
struct RunRelaxation {
  alignas(64) double rho[kLesChunk];
  alignas(64) double ux[kLesChunk];
  alignas(64) double uy[kLesChunk];
  alignas(64) double pi_xx[kLesChunk];
  alignas(64) double pi_xy[kLesChunk];
  alignas(64) double pi_yy[kLesChunk];
  alignas(64) double tau[kLesChunk];
  alignas(64) double omega[kLesChunk];
};

// The moments, stress and LES relaxation time of cells [x_begin, x_end)
// (cell_relaxation, the first half of collide_cell<kOp, true, ...>) into
// run, as a loop of its own (les_pass.hpp).
template <class Real, CollisionOperator kOp, bool kForce, bool kWallForce>
void les_relaxation_pass(const RowSources<Real> rs, int x_begin, int x_end, const RowRelaxation row,
                         const KernelInputs<Real>& k, const double* wall_ax, RunRelaxation& run) {
  constexpr bool kForced = kForce || kWallForce;
  const double tau0 = row.tau0, omega0 = row.omega0, les_coefficient = k.les_coefficient;
#pragma omp simd
  for (int x = x_begin; x < x_end; ++x) {
    double f[kQ];
    for (int i = 0; i < kQ; ++i) f[i] = load_population(rs.src[i][x], i);
    const double cell_ax = kWallForce ? k.accel_x + wall_ax[x] : k.accel_x;
    const CellRelaxation r =
        cell_relaxation<kOp, true, kForced>(f, RowRelaxation{tau0, omega0}, les_coefficient, cell_ax, k.accel_y);
    const int c = x - x_begin;
    run.rho[c] = r.rho;
    run.ux[c] = r.ux;
    run.uy[c] = r.uy;
    run.pi_xx[c] = r.pi.xx;
    run.pi_xy[c] = r.pi.xy;
    run.pi_yy[c] = r.pi.yy;
    run.tau[c] = r.tau;
    run.omega[c] = r.omega;
  }
}

// Columns [x_begin, x_end) of one row: a run of the interior (unit-stride
// sources, row_sources) or one seam cell (cell_pointers), by the same code so
// that every cell's arithmetic is compiled alike. With kLes each cell relaxes
// with the moments, stress and tau* that les_relaxation_pass left in run for
// it (the regularized operator then reads no population: relax_populations
// needs only those), otherwise the cell's relaxation is computed here, with
// the row's tau0. With kCapture each column's state goes to the row's capture
// at x; with kWallForce each cell adds its column's wall acceleration wall_ax[x].
template <class Real, CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce, bool kCapture>
void collide_span(const RowSources<Real> rs, int x_begin, int x_end, double row_tau, double row_omega,
                  const RunRelaxation* run, const KernelInputs<Real>& k, const double* wall_ax,
                  const RowCapture& capture, RowSums& sums) {
  constexpr bool kForced = kForce || kWallForce;
  constexpr bool kReadsPopulations = !kLes || kCapture || kOp == CollisionOperator::kBgk;
  if constexpr (kCapture) {
    // The streamed populations are copied out first, one direction at a time, so that the
    // collision loop stores only four values beside the populations. A cell's slots are
    // written only by its own collision, so the copy reads what the loop below reads.
    for (int i = 0; i < kQ; ++i) {
      const Real* const from = rs.src[i];
      double* const to = capture.streamed[i];
#pragma omp simd
      for (int x = x_begin; x < x_end; ++x) to[x] = load_population(from[x], i);
    }
  }
  // Locals, not capture's members: read through the reference in the loop, GCC reloaded
  // and broadcast each pointer and stored with scatters.
  double* const capture_rho = capture.rho;
  double* const capture_ux = capture.ux;
  double* const capture_uy = capture.uy;
  double* const capture_tau = capture.tau;
  double mass = 0, mx = 0, my = 0, max_u2 = 0;
#pragma omp simd reduction(+ : mass, mx, my) reduction(max : max_u2)
  for (int x = x_begin; x < x_end; ++x) {
    double f[kQ] = {};
    if constexpr (kReadsPopulations)
      for (int i = 0; i < kQ; ++i) f[i] = load_population(rs.src[i][x], i);
    const double cell_ax = kWallForce ? k.accel_x + wall_ax[x] : k.accel_x;
    const CellRelaxation r = [&] {
      if constexpr (kLes) {
        const int c = x - x_begin;
        return CellRelaxation{run->rho[c], run->ux[c],  run->uy[c], {run->pi_xx[c], run->pi_xy[c], run->pi_yy[c]},
                              run->tau[c], run->omega[c]};
      } else {
        // Scalars, not a RowRelaxation read per cell: GCC does not vectorize the copy.
        return cell_relaxation<kOp, false, kForced>(f, RowRelaxation{row_tau, row_omega}, 0.0, cell_ax, k.accel_y);
      }
    }();
    relax_populations<kOp, kForced>(f, r, cell_ax, k.accel_y);
    for (int i = 0; i < kQ; ++i) rs.dst[i][x] = store_population<Real>(f[i], i);
    if constexpr (kCapture) {
      capture_rho[x] = r.rho;
      capture_ux[x] = r.ux;
      capture_uy[x] = r.uy;
      capture_tau[x] = r.tau;
    }
    mass += r.rho;
    mx += r.rho * r.ux;
    my += r.rho * r.uy;
    max_u2 = std::max(max_u2, r.ux * r.ux + r.uy * r.uy);
  }
  sums.mass += mass;
  sums.mx += mx;
  sums.my += my;
  sums.max_u2 = std::max(sums.max_u2, max_u2);
}

template <class Real, CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce, bool kCapture>
void collide_interior(const RowSources<Real> rs, int x_begin, int x_end, const RowRelaxation& row,
                      const KernelInputs<Real>& k, const double* wall_ax, const RowCapture& capture,
                      RowSums& sums) {
  if constexpr (!kLes) {
    collide_span<Real, kOp, false, kForce, kWallForce, kCapture>(rs, x_begin, x_end, row.tau0, row.omega0,
                                                                 nullptr, k, wall_ax, capture, sums);
  } else {
    RunRelaxation run;
    for (int begin = x_begin; begin < x_end; begin += kLesChunk) {
      const int end = std::min(x_end, begin + kLesChunk);
      les_relaxation_pass<Real, kOp, kForce, kWallForce>(rs, begin, end, row, k, wall_ax, run);
      collide_span<Real, kOp, true, kForce, kWallForce, kCapture>(rs, begin, end, row.tau0, row.omega0, &run, k,
                                                                  wall_ax, capture, sums);
    }
  }
}

// Runs of captured cells closer than this many columns share one capture
// span: each span boundary costs the vectorised loop a prologue and an
// epilogue, and a dense bed has about 40 short runs per row.
inline constexpr int kCaptureSpanGap = 16;

template <class Real, CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce, bool kCapture>
void collide_columns(const RowSources<Real>& rs, int x_begin, int x_end, const KernelInputs<Real>& k,
                     int y, const double* wall_ax, const RowCapture& capture, RowSums& sums) {
  if (x_end <= x_begin) return;
  collide_interior<Real, kOp, kLes, kForce, kWallForce, kCapture>(rs, x_begin, x_end, k.rows[y], k, wall_ax,
                                                                 capture, sums);
}

// One row: the two seam columns (which wrap periodically), then the
// unit-stride interior. Without captured cells the interior is one span. With
// them, only the capture spans (runs of captured cells, merged across gaps
// under kCaptureSpanGap) store the captured state, the free columns between
// them are collided as plain spans: a capture writes 13 values a cell beside
// the 9 populations, which made a whole captured row cost twice a free one.
// A span of one run captures straight into its slots; a merged span into the
// thread's scratch, whose run columns are copied out after it.
template <class Real, CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce>
FluidStepTotals stream_collide_row(const LatticePass<Real>& pass, const KernelInputs<Real>& k,
                                   CapturedCells& captured, int y, const double* wall_ax) {
  const std::span<const CapturedCells::Run> runs = captured.row_runs(y);
  const int nx = pass.in->nx();
  RowSums sums;
  for (int x : {0, nx - 1}) {
    const RowSources<Real> cp = cell_pointers(pass, k.boundary, x, y);
    const CapturedCells::Run* seam = nullptr;
    for (const CapturedCells::Run& r : runs)
      if (r.x_begin <= x && x < r.x_end) seam = &r;
    if (seam == nullptr) {
      collide_columns<Real, kOp, kLes, kForce, kWallForce, false>(cp, x, x + 1, k, y, wall_ax, RowCapture{}, sums);
    } else {
      const std::size_t slot = seam->first_slot + (x - seam->x_begin);
      collide_columns<Real, kOp, kLes, kForce, kWallForce, true>(
          cp, x, x + 1, k, y, wall_ax, slot_capture(captured, {x, x + 1, slot}), sums);
      record_collided_at(captured, slot, cp, x, x + 1, k.collided_base);
    }
  }
  const RowSources<Real> rs = row_sources(pass, k.boundary, y);
  const int interior_end = nx - 1;
  int x = 1;
  for (std::size_t first = 0; first < runs.size();) {
    std::size_t last = first;
    while (last + 1 < runs.size() && runs[last + 1].x_begin - runs[last].x_end < kCaptureSpanGap) ++last;
    const int span_begin = std::max(runs[first].x_begin, 1);
    const int span_end = std::min(runs[last].x_end, interior_end);
    if (span_end > span_begin) {
      collide_columns<Real, kOp, kLes, kForce, kWallForce, false>(rs, x, span_begin, k, y, wall_ax, RowCapture{}, sums);
      const bool one_run = first == last;
      const RowCapture capture = one_run ? slot_capture(captured, runs[first]) : row_capture(nx);
      collide_columns<Real, kOp, kLes, kForce, kWallForce, true>(rs, span_begin, span_end, k, y, wall_ax,
                                                                capture, sums);
      for (std::size_t r = first; r <= last; ++r) {
        const int run_begin = std::max(runs[r].x_begin, 1), run_end = std::min(runs[r].x_end, interior_end);
        if (run_end <= run_begin) continue;
        const std::size_t slot = runs[r].first_slot + (run_begin - runs[r].x_begin);
        if (!one_run) copy_captured(captured, slot, capture, run_begin, run_end);
        record_collided_at(captured, slot, rs, run_begin, run_end, k.collided_base);
      }
      x = span_end;
    }
    first = last + 1;
  }
  collide_columns<Real, kOp, kLes, kForce, kWallForce, false>(rs, x, interior_end, k, y, wall_ax, RowCapture{}, sums);
  return {sums.mass, sums.mx, sums.my, sums.max_u2};
}

// Totals are reduced per row, then over rows in order: the sums do not depend
// on the thread count, so a run is bit-reproducible with any number of threads.
template <class Real, CollisionOperator kOp, bool kLes, bool kForce>
FluidStepTotals stream_collide_kernel(const LatticePass<Real>& pass, const KernelInputs<Real>& k,
                                      CapturedCells& captured,
                                      std::vector<FluidStepTotals>& rows) {
  const int ny = pass.in->ny();
  rows.resize(ny);
#pragma omp parallel for schedule(static)
  for (int y = 0; y < ny; ++y) {
    const std::span<const double> wall =
        y == 0 ? k.wall_ax_bottom : (y == ny - 1 ? k.wall_ax_top : std::span<const double>{});
    rows[y] = wall.empty()
                  ? stream_collide_row<Real, kOp, kLes, kForce, false>(pass, k, captured, y, nullptr)
                  : stream_collide_row<Real, kOp, kLes, kForce, true>(pass, k, captured, y, wall.data());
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

template <class Real, CollisionOperator kOp, bool kLes>
FluidStepTotals dispatch_force(const LatticePass<Real>& pass, const KernelInputs<Real>& k,
                               CapturedCells& captured, std::vector<FluidStepTotals>& rows) {
  if (k.accel_x != 0.0 || k.accel_y != 0.0)
    return stream_collide_kernel<Real, kOp, kLes, true>(pass, k, captured, rows);
  return stream_collide_kernel<Real, kOp, kLes, false>(pass, k, captured, rows);
}

template <class Real, CollisionOperator kOp>
FluidStepTotals dispatch_les(const LatticePass<Real>& pass, const KernelInputs<Real>& k, bool les,
                             CapturedCells& captured, std::vector<FluidStepTotals>& rows) {
  if (les) return dispatch_force<Real, kOp, true>(pass, k, captured, rows);
  return dispatch_force<Real, kOp, false>(pass, k, captured, rows);
}

template <class Real>
FluidStepTotals dispatch_operator(const LatticePass<Real>& pass, const KernelInputs<Real>& k,
                                  CollisionOperator op, bool les, CapturedCells& captured,
                                  std::vector<FluidStepTotals>& rows) {
  if (op == CollisionOperator::kRegularized)
    return dispatch_les<Real, CollisionOperator::kRegularized>(pass, k, les, captured, rows);
  return dispatch_les<Real, CollisionOperator::kBgk>(pass, k, les, captured, rows);
}

// The current post-collision state in the pull layout, as put(slot, stored)
// calls (population slot / cells of the stored value): where the AA lattice holds streamed populations,
// f_i(x, y) came from the post-collision population at its pull source.
template <class Real, class Put>
void for_each_post_collision(const BasicLbmField<Real>& lattice, BoundaryY boundary,
                             bool streamed_in_place, Put&& put) {
  const std::size_t cells = lattice.cells();
  for (int y = 0; y < lattice.ny(); ++y) {
    for (int x = 0; x < lattice.nx(); ++x) {
      for (int i = 0; i < kQ; ++i) {
        if (streamed_in_place) {
          put(pull_source_slot(lattice, boundary, i, x, y), lattice.at(kOpposite[i], x, y));
        } else {
          put(i * cells + lattice.index(x, y), lattice.at(i, x, y));
        }
      }
    }
  }
}

}  // namespace

FluidSolver::FluidSolver(int nx, int ny, const CollisionParameters& collision,
                         BoundaryY boundary, StreamingScheme streaming,
                         PopulationPrecision precision)
    : collision_(collision),
      boundary_(boundary),
      streaming_(streaming),
      precision_(precision),
      row_tau0_(ny, collision.tau0),
      rows_(ny, RowRelaxation{collision.tau0, 1.0 / collision.tau0}) {
  if (!(collision.tau0 > 0.5)) throw std::invalid_argument("FluidSolver: tau0 must exceed 1/2");
  if (collision.smagorinsky_constant < 0)
    throw std::invalid_argument("FluidSolver: the Smagorinsky constant must be >= 0");
  const bool two_lattices = streaming_ == StreamingScheme::kPull;
  if (precision_ == PopulationPrecision::kFloat64) {
    lattice_ = LbmField(nx, ny);
    if (two_lattices) next_ = LbmField(nx, ny);
  } else {
    lattice32_ = LbmField32(nx, ny);
    if (two_lattices) next32_ = LbmField32(nx, ny);
  }
  set_captured_cells({});
}

int FluidSolver::nx() const { return float32() ? lattice32_.nx() : lattice_.nx(); }
int FluidSolver::ny() const { return float32() ? lattice32_.ny() : lattice_.ny(); }
std::size_t FluidSolver::cells() const { return float32() ? lattice32_.cells() : lattice_.cells(); }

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
  const std::size_t n = cells();
  if (rho.size() != n || ux.size() != n || uy.size() != n)
    throw std::invalid_argument("FluidSolver::initialize_equilibrium: field size mismatch");
  with_lattice([&](auto& lattice) {
    using Real = std::remove_reference_t<decltype(lattice.raw()[0])>;
    for (int i = 0; i < kQ; ++i) {
      Real* f = lattice.direction(i);
      for (std::size_t c = 0; c < n; ++c)
        f[c] = store_population<Real>(equilibrium(i, rho[c], ux[c], uy[c]), i);
    }
  });
  streamed_in_place_ = false;
}

template <class Real>
FluidStepTotals FluidSolver::stream_collide_on(BasicLbmField<Real>& lattice, BasicLbmField<Real>& next) {
  LatticePass<Real> pass{PassKind::kPull, &lattice, &next};
  if (streaming_ == StreamingScheme::kAa)
    pass = {streamed_in_place_ ? PassKind::kAaLocal : PassKind::kAaNeighbour, &lattice, &lattice};
  Real* const collided_base = pass.out->raw().data();
  collided_base_ = collided_base;
  const double cs = collision_.smagorinsky_constant;
  const KernelInputs<Real> k{boundary_,   collided_base,   rows_.data(), 18.0 * cs * cs, accel_x_,
                             accel_y_,    wall_ax_bottom_, wall_ax_top_};
  return dispatch_operator(pass, k, collision_.op, cs != 0.0, captured_, row_totals_);
}

FluidStepTotals FluidSolver::stream_collide() {
  if (float32()) return stream_collide_on(lattice32_, next32_);
  return stream_collide_on(lattice_, next_);
}

void FluidSolver::finish_step() {
  if (streaming_ == StreamingScheme::kPull) {
    lattice_.raw().swap(next_.raw());
    lattice32_.raw().swap(next32_.raw());
  } else {
    streamed_in_place_ = !streamed_in_place_;
  }
  collided_base_ = nullptr;
}

double* FluidSolver::collided_populations() {
  return float32() ? nullptr : static_cast<double*>(collided_base_);
}
float* FluidSolver::collided_populations_float32() {
  return float32() ? static_cast<float*>(collided_base_) : nullptr;
}

void FluidSolver::streamed_populations(int x, int y, double (&f)[kQ]) const {
  with_lattice([&](const auto& lattice) {
    for (int i = 0; i < kQ; ++i) {
      f[i] = streamed_in_place_ ? load_population(lattice.at(kOpposite[i], x, y), i)
                                : load_population(lattice.raw()[pull_source_slot(lattice, boundary_, i, x, y)], i);
    }
  });
}

std::span<const double> FluidSolver::post_collision_populations(std::vector<double>& scratch) const {
  if (!float32() && !streamed_in_place_) return lattice_.raw();
  scratch.resize(population_count());
  with_lattice([&](const auto& lattice) {
    const std::size_t n = lattice.cells();
    for_each_post_collision(lattice, boundary_, streamed_in_place_, [&](std::size_t slot, auto stored) {
      scratch[slot] = load_population(stored, static_cast<int>(slot / n));
    });
  });
  return scratch;
}

std::vector<double> FluidSolver::post_collision_populations() const {
  std::vector<double> scratch;
  const std::span<const double> p = post_collision_populations(scratch);
  return {p.begin(), p.end()};
}

std::size_t FluidSolver::population_count() const { return kQ * cells(); }

void FluidSolver::check_population_count(std::size_t n, const char* caller) const {
  if (n != population_count())
    throw std::invalid_argument(std::string("FluidSolver::") + caller + ": " + std::to_string(n) +
                                " populations for " + std::to_string(population_count()));
}

void FluidSolver::restore_post_collision_populations(std::vector<double> populations) {
  check_population_count(populations.size(), "restore_post_collision_populations");
  if (float32()) {
    const std::size_t n = cells();
    for (std::size_t slot = 0; slot < populations.size(); ++slot)
      lattice32_.raw()[slot] = store_population<float>(populations[slot], static_cast<int>(slot / n));
  } else {
    lattice_.raw() = std::move(populations);
  }
  streamed_in_place_ = false;
}

std::span<const double> FluidSolver::stored_populations(std::vector<double>& scratch) const {
  if (!float32()) return post_collision_populations(scratch);
  scratch.resize(population_count());
  for_each_post_collision(lattice32_, boundary_, streamed_in_place_,
                          [&](std::size_t slot, float stored) { scratch[slot] = stored; });
  return scratch;
}

void FluidSolver::restore_stored_populations(std::vector<double> stored) {
  check_population_count(stored.size(), "restore_stored_populations");
  if (!float32()) {
    restore_post_collision_populations(std::move(stored));
    return;
  }
  for (std::size_t slot = 0; slot < stored.size(); ++slot) {
    const float value = static_cast<float>(stored[slot]);
    if (static_cast<double>(value) != stored[slot] && std::isfinite(stored[slot]))
      throw std::invalid_argument(
          "FluidSolver::restore_stored_populations: a stored value is not a float32 (the state "
          "was written with float64 storage)");
    lattice32_.raw()[slot] = value;
  }
  streamed_in_place_ = false;
}

void FluidSolver::set_wall_acceleration(std::span<const double> bottom,
                                        std::span<const double> top) {
  if (boundary_ != BoundaryY::kSlipWalls)
    throw std::invalid_argument("FluidSolver::set_wall_acceleration: only slip walls take a wall stress");
  const std::size_t columns = static_cast<std::size_t>(nx());
  if (bottom.size() != columns || top.size() != columns)
    throw std::invalid_argument("FluidSolver::set_wall_acceleration: one value per column expected");
  wall_ax_bottom_.assign(bottom.begin(), bottom.end());
  wall_ax_top_.assign(top.begin(), top.end());
}

double FluidSolver::acceleration_x_at(int x, int y) const {
  if (y == 0 && !wall_ax_bottom_.empty()) return accel_x_ + wall_ax_bottom_[x];
  if (y == ny() - 1 && !wall_ax_top_.empty()) return accel_x_ + wall_ax_top_[x];
  return accel_x_;
}

FluidStepTotals FluidSolver::step() {
  const FluidStepTotals totals = stream_collide();
  finish_step();
  return totals;
}

// The kernel's own source pointers, so that the row vectorises like the
// kernel: the wall model reads two rows each step.
void FluidSolver::streamed_row_velocity_x(int y, std::vector<double>& ux) const {
  ux.resize(nx());
  double* const out = ux.data();
  with_lattice([&](const auto& lattice) {
    using Field = std::remove_cvref_t<decltype(lattice)>;
    using Real = std::remove_cvref_t<decltype(lattice.raw()[0])>;
    // A pass that is only read from: out is never written through.
    const LatticePass<Real> pass{streamed_in_place_ ? PassKind::kAaLocal : PassKind::kPull, &lattice,
                                 const_cast<Field*>(&lattice)};
    const auto velocity = [&](const RowSources<Real>& rs, int x_begin, int x_end) {
#pragma omp simd
      for (int x = x_begin; x < x_end; ++x) {
        double f[kQ];
        for (int i = 0; i < kQ; ++i) f[i] = load_population(rs.src[i][x], i);
        out[x] = cell_moments(f, accel_x_, accel_y_).ux;
      }
    };
    const int columns = lattice.nx();
    for (int x : {0, columns - 1}) velocity(cell_pointers(pass, boundary_, x, y), x, x + 1);
    velocity(row_sources(pass, boundary_, y), 1, columns - 1);
  });
}

void FluidSolver::compute_macroscopic(MacroscopicFields& out) const {
  const std::size_t n = cells();
  out.rho.resize(n);
  out.ux.resize(n);
  out.uy.resize(n);
  const int columns = nx(), rows = ny();
#pragma omp parallel for schedule(static)
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < columns; ++x) {
      double f[kQ];
      streamed_populations(x, y, f);
      const CellMoments m = cell_moments(f, acceleration_x_at(x, y), accel_y_);
      const std::size_t c = static_cast<std::size_t>(y) * columns + x;
      out.rho[c] = m.rho;
      out.ux[c] = m.ux;
      out.uy[c] = m.uy;
    }
  }
}

}  // namespace pf::lbm
