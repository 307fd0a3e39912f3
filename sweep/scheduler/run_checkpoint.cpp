// The run checkpoint blob: a tag, the drop_columns count, then the parts, all through the
// engine's ByteWriter (in-memory representation, same build only, like the engine bytes).
#include "sweep/scheduler/run_checkpoint.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/state/byte_codec.hpp"
#include "sweep/scheduler/byte_fields.hpp"

namespace sandpile::scheduler {

namespace {
constexpr std::uint32_t checkpoint_tag = 0x53505243u;  // "SPRC": between drops
constexpr std::uint32_t in_drop_tag = 0x5350524Du;     // "SPRM": inside a drop, centres last

// Sorted by id, so that the same state gives the same bytes.
void write_centres(ByteWriter& out, const GrainCentres& centres) {
  std::vector<std::int64_t> ids;
  ids.reserve(centres.size());
  for (const auto& [id, x] : centres) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  std::vector<double> xy;
  xy.reserve(2 * ids.size());
  for (const auto id : ids) {
    const Eigen::Vector2d& x = centres.at(id);
    xy.push_back(x.x());
    xy.push_back(x.y());
  }
  out.vector(ids);
  out.vector(xy);
}

GrainCentres read_centres(ByteReader& in) {
  const auto ids = in.vector<std::int64_t>();
  const auto xy = in.vector<double>();
  if (xy.size() != 2 * ids.size()) throw std::runtime_error("run checkpoint: bad grain centres");
  GrainCentres centres;
  centres.reserve(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k)
    centres.emplace(ids[k], Eigen::Vector2d(xy[2 * k], xy[2 * k + 1]));
  return centres;
}
}  // namespace

std::vector<std::byte> encode_checkpoint(const RunCheckpoint& checkpoint) {
  ByteWriter out;
  out.tag(checkpoint.centres_before ? in_drop_tag : checkpoint_tag);
  write_records(out, checkpoint.drops);  // first: it checks the record layout
  write_record(out, checkpoint.previous);
  out.value(checkpoint.wall_s);
  out.vector(checkpoint.engine);
  if (checkpoint.centres_before) write_centres(out, *checkpoint.centres_before);
  return out.take();
}

RunCheckpoint decode_checkpoint(std::span<const std::byte> bytes) {
  ByteReader in(bytes);
  const auto tag = in.value<std::uint32_t>();
  if (tag != checkpoint_tag && tag != in_drop_tag)
    throw std::runtime_error("checkpoint: unexpected section (another build or scene?)");
  RunCheckpoint checkpoint;
  checkpoint.drops = read_records(in);
  checkpoint.previous = read_record(in);
  checkpoint.wall_s = in.value<double>();
  checkpoint.engine = in.vector<std::byte>();
  if (tag == in_drop_tag) checkpoint.centres_before = read_centres(in);
  if (!in.done()) throw std::runtime_error("run checkpoint: trailing bytes");
  return checkpoint;
}

}  // namespace sandpile::scheduler
