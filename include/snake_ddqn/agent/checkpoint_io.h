// Reading and writing checkpoint files (checkpoint.h describes the format). Includes torch: only for
// src/agent/*.cpp and tests.
#ifndef SNAKE_DDQN_AGENT_CHECKPOINT_IO_H
#define SNAKE_DDQN_AGENT_CHECKPOINT_IO_H

#include <torch/torch.h>

#include <cstdint>
#include <string>

#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/rl/task/observation.h"

namespace snake_ddqn
{
/// 64-bit FNV-1a of `size` bytes.
std::uint64_t fnv1a64(const char* data, std::size_t size);

/// Serialises `archive` behind the header (the magic of `kind`, format version, `shape`, payload size,
/// checksum) and writes it atomically to `path` (writeFileAtomically; CheckpointError on failure).
void writeCheckpointFile(const std::string& path, const NetworkShape& shape, torch::serialize::OutputArchive& archive,
                         CheckpointKind kind = CheckpointKind::TRAINING);

/// Throws CheckpointError unless the torch archive of `size` bytes at `data` is a valid zip whose code/
/// sources hold class declarations with attributes only (what OutputArchive writes): no method, so no
/// __setstate__ or other TorchScript that torch's loader would run.
void checkArchiveHasNoCode(const std::string& path, const char* data, std::size_t size);

/// Largest checkpoint file readCheckpointFile reads into memory [bytes] (the paper's network with a full
/// replay memory: about 6 MB).
constexpr std::uintmax_t kMaxCheckpointBytes = std::uintmax_t(4) << 30;

/// Reads `path`, verifies the header (magic, version, payload size, checksum) and the archive's code
/// (checkArchiveHasNoCode), and only then lets torch parse the payload into `archive`. Returns the stored
/// shape and, in `kind` when given, which container it is (either is accepted). Throws CheckpointError for a
/// missing, unreadable, truncated, corrupt or foreign file; torch errors are converted to CheckpointError too.
NetworkShape readCheckpointFile(const std::string& path, torch::serialize::InputArchive& archive,
                                CheckpointKind* kind = nullptr);

/// Typed reads of a checkpoint archive entry; CheckpointError naming `path` and `key` when missing or of
/// another type. Tensors are 1-D of `dtype` (stored as buffers).
long long checkpointInt(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path);
double checkpointDouble(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path);
std::string checkpointString(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path);
torch::Tensor checkpointTensor(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path,
                               torch::ScalarType dtype);
torch::serialize::InputArchive checkpointSection(torch::serialize::InputArchive& archive, const std::string& key,
                                                 const std::string& path);

/// readCheckpointInfo that also hands back the parsed archive (one read of the file).
CheckpointInfo readCheckpointInfo(const std::string& path, torch::serialize::InputArchive& archive);

/// Throws CheckpointError unless `stored` equals `expected`, naming both shapes.
void checkShape(const std::string& path, const NetworkShape& stored, const NetworkShape& expected);
/// Throws CheckpointError unless the checkpoint's observation (TrainingState::observation) is `encoder`'s.
void checkObservation(const std::string& path, const std::string& stored, const ObservationEncoder& encoder);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_CHECKPOINT_IO_H
