// The particle diagnostics' checkpoint sections (see diagnostics_sections.hpp).
#include "engine/sim/diagnostics_sections.hpp"

#include <utility>

namespace pf::sim::checkpoint_io {

namespace {
constexpr std::size_t kSaltationBytes = 4 + 1 + 4 + 2 * 8;
}  // namespace

std::string saltation_section(const std::vector<diag::SaltationRecord>& records) {
  ByteBuffer b;
  b.put(static_cast<std::uint64_t>(records.size()));
  for (const diag::SaltationRecord& r : records) {
    b.put(static_cast<std::int32_t>(r.id));
    b.put(static_cast<std::uint8_t>(r.saltated ? 1 : 0));
    b.put(static_cast<std::int32_t>(r.order));
    b.put(r.first_saltation_time_s);
    b.put(r.max_lift_m);
  }
  return b.bytes();
}

std::vector<diag::SaltationRecord> parse_saltation(Cursor& c) {
  std::vector<diag::SaltationRecord> records(c.get_count(kSaltationBytes));
  for (diag::SaltationRecord& r : records) {
    r.id = c.get<std::int32_t>();
    r.saltated = c.get<std::uint8_t>() != 0;
    r.order = c.get<std::int32_t>();
    r.first_saltation_time_s = c.get<double>();
    r.max_lift_m = c.get<double>();
  }
  return records;
}

std::string statistics_section(const diag::ParticleStatistics& s) {
  ByteBuffer b;
  b.put_doubles(s.sum_vx_m_s());
  b.put_doubles(s.final_vx_m_s());
  b.put_doubles(s.times_s());
  b.put_doubles(s.swarm_vx_m_s());
  return b.bytes();
}

diag::ParticleStatistics parse_statistics(Cursor& c) {
  std::vector<double> sum = c.get_doubles();
  std::vector<double> last = c.get_doubles();
  std::vector<double> times = c.get_doubles();
  std::vector<double> swarm = c.get_doubles();
  if (swarm.size() != times.size() || last.size() != sum.size())
    c.corrupt("the statistics accumulators differ in length");
  diag::ParticleStatistics statistics;
  statistics.restore(std::move(sum), std::move(last), std::move(times), std::move(swarm));
  return statistics;
}

}  // namespace pf::sim::checkpoint_io
