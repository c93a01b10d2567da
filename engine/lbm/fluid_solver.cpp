// The fused pull stream-collide kernel (see fluid_solver.hpp).
#include "engine/lbm/fluid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <stdexcept>
#include <string>

#include <omp.h>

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
struct KernelInputs {
  BoundaryY boundary;
  SolidWeighting weighting;  // of the covered cells' solid term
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

// What a covered cell's solid term reads and writes (CoveredCells' inputs
// and outputs): element x of each array for column x of one span of a row
// (see stream_collide_row).
struct RowSolid {
  const double* solid_fraction;
  const double* solid_velocity_x;
  const double* solid_velocity_y;
  double* gained_x;
  double* gained_y;
};

// Run r's slots, shifted so that column x of the run is element x.
inline RowSolid slot_solid(CoveredCells& covered, const CoveredCells::Run& r) {
  const std::ptrdiff_t shift = static_cast<std::ptrdiff_t>(r.first_slot) - r.x_begin;
  return {covered.solid_fraction() + shift, covered.solid_velocity_x() + shift,
          covered.solid_velocity_y() + shift, covered.gained_x() + shift, covered.gained_y() + shift};
}

// visit(x, slot, count) for each run's part within [x_begin, x_end): columns x .. x + count - 1
// and their slots from `slot` on, consecutive in both.
template <class Visit>
void for_each_run_part(std::span<const CoveredCells::Run> runs, int x_begin, int x_end,
                       Visit&& visit) {
  for (const CoveredCells::Run& r : runs) {
    const int begin = std::max(r.x_begin, x_begin), end = std::min(r.x_end, x_end);
    if (end > begin) visit(begin, r.first_slot + (begin - r.x_begin), end - begin);
  }
}

// The calling thread's row of solid inputs and outputs for a span that is
// not exactly one run (several runs and the gaps between them, or a run
// widened to the SIMD grid): columns [x_begin, x_end) start as plain fluid
// (solid fraction 0), then take the runs' slots. Scratch that lives
// with the thread, so that no solver state depends on the thread count.
inline RowSolid span_solid(int nx, const CoveredCells& covered, std::span<const CoveredCells::Run> runs,
                                  int x_begin, int x_end) {
  thread_local std::vector<double> storage;
  storage.resize(5 * static_cast<std::size_t>(nx));
  double* const fraction = storage.data();
  double* const velocity_x = fraction + nx;
  double* const velocity_y = velocity_x + nx;
  std::fill(fraction + x_begin, fraction + x_end, 0.0);
  std::fill(velocity_x + x_begin, velocity_x + x_end, 0.0);
  std::fill(velocity_y + x_begin, velocity_y + x_end, 0.0);
  for_each_run_part(runs, x_begin, x_end, [&](int x, std::size_t slot, int count) {
    std::copy_n(covered.solid_fraction() + slot, count, fraction + x);
    std::copy_n(covered.solid_velocity_x() + slot, count, velocity_x + x);
    std::copy_n(covered.solid_velocity_y() + slot, count, velocity_y + x);
  });
  return {fraction, velocity_x, velocity_y, velocity_y + nx, velocity_y + 2 * nx};
}

// The momentum of such a span's run columns into the runs' slots.
inline void copy_gained(CoveredCells& covered, std::span<const CoveredCells::Run> runs, const RowSolid& solid,
                        int x_begin, int x_end) {
  for_each_run_part(runs, x_begin, x_end, [&](int x, std::size_t slot, int count) {
    std::copy_n(solid.gained_x + x, count, covered.gained_x() + slot);
    std::copy_n(solid.gained_y + x, count, covered.gained_y() + slot);
  });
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
                         const KernelInputs& k, const double* wall_ax, RunRelaxation& run) {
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
// the row's tau0. With kCovered each column x is a partially saturated cell
// of solid fraction solid.solid_fraction[x] (0: plain fluid, bit for bit):
// f' = (1 - B) f_fluid + B (f + Omega_s), Omega_s_i = f_-i - f_i +
// f_eq_i(rho, u_s) - f_eq_-i(rho, u), with f the streamed populations, rho
// and u their moments (the Guo half-force shift included) and B from the
// cell's tau (docs/method.md section 5); the momentum the solid term gave the
// fluid goes to solid.gained_*[x]. With kWallForce each cell adds its
// column's wall acceleration wall_ax[x].
template <class Real, CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce, bool kCovered>
void collide_span(const RowSources<Real> rs, int x_begin, int x_end, double row_tau, double row_omega,
                  const RunRelaxation* run, const KernelInputs& k, const double* wall_ax,
                  const RowSolid& solid, RowSums& sums) {
  constexpr bool kForced = kForce || kWallForce;
  constexpr bool kReadsPopulations = !kLes || kCovered || kOp == CollisionOperator::kBgk;
  // Locals, not solid's members: read through the reference in the loop, GCC reloads and
  // broadcasts each pointer and stores with scatters.
  const double* const solid_fraction = solid.solid_fraction;
  const double* const solid_velocity_x = solid.solid_velocity_x;
  const double* const solid_velocity_y = solid.solid_velocity_y;
  double* const gained_x = solid.gained_x;
  double* const gained_y = solid.gained_y;
  const SolidWeighting weighting = k.weighting;
  double mass = 0, mx = 0, my = 0, max_u2 = 0;
#pragma omp simd reduction(+ : mass, mx, my) reduction(max : max_u2)
  for (int x = x_begin; x < x_end; ++x) {
    double f[kQ] = {};
    if constexpr (kReadsPopulations)
      for (int i = 0; i < kQ; ++i) f[i] = load_population(rs.src[i][x], i);
    double streamed[kQ];
    if constexpr (kCovered) {
#pragma GCC unroll 9
      for (int i = 0; i < kQ; ++i) streamed[i] = f[i];
    }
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
    if constexpr (kCovered) {
      // B = 1 exactly at eps = 1 under either weighting (t / t).
      const double weight = solid_weight(weighting, solid_fraction[x], r.tau);
      const SolidExchange gained = blend_solid_term(f, streamed, r, weight, solid_velocity_x[x], solid_velocity_y[x]);
      gained_x[x] = gained.x;
      gained_y[x] = gained.y;
    }
    for (int i = 0; i < kQ; ++i) rs.dst[i][x] = store_population<Real>(f[i], i);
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

template <class Real, CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce, bool kCovered>
void collide_columns(const RowSources<Real>& rs, int x_begin, int x_end, const KernelInputs& k, int y,
                     const double* wall_ax, const RowSolid& solid, RowSums& sums) {
  if (x_end <= x_begin) return;
  const RowRelaxation& row = k.rows[y];
  if constexpr (!kLes) {
    collide_span<Real, kOp, false, kForce, kWallForce, kCovered>(rs, x_begin, x_end, row.tau0, row.omega0,
                                                                 nullptr, k, wall_ax, solid, sums);
  } else {
    RunRelaxation run;
    for (int begin = x_begin; begin < x_end; begin += kLesChunk) {
      const int end = std::min(x_end, begin + kLesChunk);
      les_relaxation_pass<Real, kOp, kForce, kWallForce>(rs, begin, end, row, k, wall_ax, run);
      collide_span<Real, kOp, true, kForce, kWallForce, kCovered>(rs, begin, end, row.tau0, row.omega0, &run, k,
                                                                  wall_ax, solid, sums);
    }
  }
}

// A covered cell costs the kernel about this many free cells' time (its solid
// term, and the free columns its widened span takes in): measured on the
// validation scene, where the covered cells' extra time on one thread is
// about twice that of as many free cells, 2026-12-17.
inline constexpr std::size_t kCoveredCellCost = 3;

struct RowBlock {
  int first, end;
};

// Thread `thread` of `threads`: a block [first, end) of consecutive items (the rows of a set,
// in order) of about equal cost; cost_below[i] is the cost of items 0 .. i - 1, for i up to the
// item count.
RowBlock balanced_block(std::span<const std::size_t> cost_below, int thread, int threads) {
  const int count = static_cast<int>(cost_below.size()) - 1;
  const std::size_t total = cost_below[count];
  // The first item whose cost below reaches the thread's share of the total.
  const auto boundary = [&](int t) {
    int lo = 0, hi = count;
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;
      if (cost_below[mid] * static_cast<std::size_t>(threads) < total * static_cast<std::size_t>(t))
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  };
  return {boundary(thread), boundary(thread + 1)};
}

// What row y costs the kernel: a free cell 1 and a covered one kCoveredCellCost, so that the
// beads along the bottom wall do not load one thread alone. Any split gives the same results:
// each row's totals are its own.
std::size_t row_cost(const CoveredCells& covered, int nx, int y) {
  return static_cast<std::size_t>(nx) +
         (kCoveredCellCost - 1) * (covered.cells_below_row(y + 1) - covered.cells_below_row(y));
}

// Calls collide(first, end) for each range of consecutive rows in `rows` (increasing).
template <class Collide>
void for_each_row_range(std::span<const int> rows, Collide&& collide) {
  for (std::size_t k = 0; k < rows.size();) {
    std::size_t last = k;
    while (last + 1 < rows.size() && rows[last + 1] == rows[last] + 1) ++last;
    collide(rows[k], rows[last] + 1);
    k = last + 1;
  }
}

// Runs of covered cells closer than this many columns share one covered
// span: each span boundary costs the vectorised loop a prologue and an
// epilogue, and a dense bed has about 40 short runs per row.
inline constexpr int kCoveredSpanGap = 16;
// Covered spans begin and end on a grid of this many columns from column 1
// (one AVX-512 vector of doubles, two of AVX2), so that every span of a row,
// covered or free, is whole vector iterations but the row's last: a span's
// scalar remainder had been a third of the covered cells' time. The free
// columns a covered span takes in have solid fraction 0.
inline constexpr int kSimdColumns = 8;

// One row: the two seam columns (which wrap periodically), then the
// unit-stride interior. Without covered cells the interior is one span. With
// them, only the covered spans (runs of covered cells widened to the
// kSimdColumns grid, merged across gaps under kCoveredSpanGap) take the solid
// term, the free columns between them are collided as plain spans. A span
// that is exactly one run reads and writes its slots directly; any other goes
// through the thread's scratch row, whose columns outside the runs are plain
// fluid.
template <class Real, CollisionOperator kOp, bool kLes, bool kForce, bool kWallForce>
FluidStepTotals stream_collide_row(const LatticePass<Real>& pass, const KernelInputs& k,
                                   CoveredCells& covered, int y, const double* wall_ax) {
  const std::span<const CoveredCells::Run> runs = covered.row_runs(y);
  const int nx = pass.in->nx();
  RowSums sums;
  for (int x : {0, nx - 1}) {
    const RowSources<Real> cp = cell_pointers(pass, k.boundary, x, y);
    const CoveredCells::Run* seam = nullptr;
    for (const CoveredCells::Run& r : runs)
      if (r.x_begin <= x && x < r.x_end) seam = &r;
    if (seam == nullptr) {
      collide_columns<Real, kOp, kLes, kForce, kWallForce, false>(cp, x, x + 1, k, y, wall_ax, RowSolid{}, sums);
    } else {
      const std::size_t slot = seam->first_slot + (x - seam->x_begin);
      collide_columns<Real, kOp, kLes, kForce, kWallForce, true>(cp, x, x + 1, k, y, wall_ax,
                                                                slot_solid(covered, {x, x + 1, slot}), sums);
    }
  }
  const RowSources<Real> rs = row_sources(pass, k.boundary, y);
  const int interior_end = nx - 1;
  // A run's interior columns, and the grid columns around them.
  const auto interior_begin = [](const CoveredCells::Run& r) { return std::max(r.x_begin, 1); };
  const auto interior_stop = [&](const CoveredCells::Run& r) { return std::min(r.x_end, interior_end); };
  const auto grid_down = [](int column) { return 1 + (column - 1) / kSimdColumns * kSimdColumns; };
  const auto grid_up = [&](int column) {
    return std::min(interior_end, 1 + (column - 1 + kSimdColumns - 1) / kSimdColumns * kSimdColumns);
  };
  int x = 1;
  for (std::size_t first = 0; first < runs.size();) {
    if (interior_stop(runs[first]) <= interior_begin(runs[first])) {  // a seam column alone
      ++first;
      continue;
    }
    std::size_t last = first;
    int span_end = grid_up(interior_stop(runs[first]));
    while (last + 1 < runs.size() && interior_stop(runs[last + 1]) > interior_begin(runs[last + 1]) &&
           interior_begin(runs[last + 1]) - interior_stop(runs[last]) < kCoveredSpanGap) {
      ++last;
      span_end = std::max(span_end, grid_up(interior_stop(runs[last])));
    }
    const int span_begin = std::max(grid_down(interior_begin(runs[first])), x);
    collide_columns<Real, kOp, kLes, kForce, kWallForce, false>(rs, x, span_begin, k, y, wall_ax, RowSolid{}, sums);
    const std::span<const CoveredCells::Run> span_runs = runs.subspan(first, last - first + 1);
    if (first == last && span_begin == interior_begin(runs[first]) && span_end == interior_stop(runs[first])) {
      collide_columns<Real, kOp, kLes, kForce, kWallForce, true>(rs, span_begin, span_end, k, y, wall_ax,
                                                                slot_solid(covered, runs[first]), sums);
    } else {
      const RowSolid solid = span_solid(nx, covered, span_runs, span_begin, span_end);
      collide_columns<Real, kOp, kLes, kForce, kWallForce, true>(rs, span_begin, span_end, k, y, wall_ax, solid,
                                                                sums);
      copy_gained(covered, span_runs, solid, span_begin, span_end);
    }
    x = span_end;
    first = last + 1;
  }
  collide_columns<Real, kOp, kLes, kForce, kWallForce, false>(rs, x, interior_end, k, y, wall_ax, RowSolid{}, sums);
  return {sums.mass, sums.mx, sums.my, sums.max_u2};
}

// Rows [first, end) into rows[first .. end - 1], on the calling thread.
template <class Real, CollisionOperator kOp, bool kLes, bool kForce>
void stream_collide_rows(const LatticePass<Real>& pass, const KernelInputs& k,
                         CoveredCells& covered, FluidStepTotals* rows, int first, int end) {
  const int ny = pass.in->ny();
  for (int y = first; y < end; ++y) {
    const std::span<const double> wall =
        y == 0 ? k.wall_ax_bottom : (y == ny - 1 ? k.wall_ax_top : std::span<const double>{});
    rows[y] =
        wall.empty()
            ? stream_collide_row<Real, kOp, kLes, kForce, false>(pass, k, covered, y, nullptr)
            : stream_collide_row<Real, kOp, kLes, kForce, true>(pass, k, covered, y, wall.data());
  }
}

// The instantiation of stream_collide_rows for an operator, the LES on or off and a body force
// or none.
template <class Real>
using RowsKernel = void (*)(const LatticePass<Real>&, const KernelInputs&, CoveredCells&,
                            FluidStepTotals*, int, int);
template <class Real, CollisionOperator kOp>
RowsKernel<Real> rows_kernel_of(bool les, bool force) {
  if (les)
    return force ? stream_collide_rows<Real, kOp, true, true>
                 : stream_collide_rows<Real, kOp, true, false>;
  return force ? stream_collide_rows<Real, kOp, false, true>
               : stream_collide_rows<Real, kOp, false, false>;
}
template <class Real>
RowsKernel<Real> rows_kernel(CollisionOperator op, bool les, const KernelInputs& k) {
  const bool force = k.accel_x != 0.0 || k.accel_y != 0.0;
  if (op == CollisionOperator::kRegularized)
    return rows_kernel_of<Real, CollisionOperator::kRegularized>(les, force);
  return rows_kernel_of<Real, CollisionOperator::kBgk>(les, force);
}

// Totals are reduced per row, then over rows in order: the sums do not depend
// on the thread count, so a run is bit-reproducible with any number of threads.
void add_row(FluidStepTotals& total, const FluidStepTotals& row) {
  total.mass += row.mass;
  total.momentum_x += row.momentum_x;
  total.momentum_y += row.momentum_y;
  total.max_speed2 = std::max(total.max_speed2, row.max_speed2);
}
FluidStepTotals sum_rows(std::span<const FluidStepTotals> rows) {
  FluidStepTotals total;
  for (const FluidStepTotals& r : rows) add_row(total, r);
  return total;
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
  set_covered_cells({});
  row_totals_.resize(ny);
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
void FluidSolver::collide_rows_on(BasicLbmField<Real>& lattice, BasicLbmField<Real>& next,
                                  RowSet set) {
  LatticePass<Real> pass{PassKind::kPull, &lattice, &next};
  if (streaming_ == StreamingScheme::kAa)
    pass = {streamed_in_place_ ? PassKind::kAaLocal : PassKind::kAaNeighbour, &lattice, &lattice};
  const double cs = collision_.smagorinsky_constant;
  const KernelInputs k{boundary_, covered_.weighting(), rows_.data(), 18.0 * cs * cs, accel_x_,
                       accel_y_,  wall_ax_bottom_,      wall_ax_top_};
  const RowsKernel<Real> kernel = rows_kernel<Real>(collision_.op, cs != 0.0, k);
  const auto collide = [&](int first, int end) {
    kernel(pass, k, covered_, row_totals_.data(), first, end);
  };
  const int nx = lattice.nx(), ny = lattice.ny();
  set_rows_.clear();
  set_cost_below_.assign(1, 0);
  for (int y = 0; y < ny; ++y) {
    if (set != RowSet::kAll && covered_.row_runs(y).empty() == (set == RowSet::kCovered)) continue;
    set_rows_.push_back(y);
    set_cost_below_.push_back(set_cost_below_.back() + row_cost(covered_, nx, y));
  }
  const std::span<const int> rows = set_rows_;
  // One thread collides in place of a team of one: entering a parallel region costs a
  // microsecond or two a step even then.
  if (set == RowSet::kFree || omp_get_max_threads() == 1) {
    for_each_row_range(rows, collide);
    return;
  }
#pragma omp parallel
  {
    const RowBlock block =
        balanced_block(set_cost_below_, omp_get_thread_num(), omp_get_num_threads());
    for_each_row_range(rows.subspan(block.first, block.end - block.first), collide);
  }
}

FluidStepTotals FluidSolver::stream_collide() {
  collide_rows(RowSet::kAll);
  return sum_rows(row_totals_);
}

FluidStepTotals FluidSolver::collide_covered_rows() {
  collide_rows(RowSet::kCovered);
  FluidStepTotals covered;
  for (const int y : set_rows_) add_row(covered, row_totals_[y]);
  return covered;
}
void FluidSolver::collide_free_rows() { collide_rows(RowSet::kFree); }

void FluidSolver::collide_rows(RowSet set) {
  if (float32())
    collide_rows_on(lattice32_, next32_, set);
  else
    collide_rows_on(lattice_, next_, set);
}

FluidStepTotals FluidSolver::row_pass_totals() const { return sum_rows(row_totals_); }

void FluidSolver::finish_step() {
  if (streaming_ == StreamingScheme::kPull) {
    lattice_.raw().swap(next_.raw());
    lattice32_.raw().swap(next32_.raw());
  } else {
    streamed_in_place_ = !streamed_in_place_;
  }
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
