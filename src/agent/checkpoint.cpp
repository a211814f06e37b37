#include <sys/types.h>  // off_t, which in_memory_adapter.h uses without including

#include <caffe2/serialize/in_memory_adapter.h>
#include <caffe2/serialize/inline_container.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/common/atomic_file.h"

namespace snake_ddqn
{
namespace
{
constexpr const char* kMagic = "SNAKE_DDQN_CHECKPOINT";
constexpr const char* kPolicyMagic = "SNAKE_DDQN_POLICY";
constexpr std::size_t kMaxHeaderBytes = 1024;

// Splits off the next '\n'-terminated line starting at `pos`; false when there is none within the header.
bool nextLine(const std::string& data, std::size_t& pos, std::string& line)
{
  const std::size_t end = data.find('\n', pos);
  if (end == std::string::npos || end > kMaxHeaderBytes)
    return false;
  line = data.substr(pos, end - pos);
  pos = end + 1;
  return true;
}

// One line of the TorchScript source that torch's OutputArchive stores for each (sub)archive under code/: a
// class declaration whose members are attributes only. Nothing here is a statement that runs.
bool isDeclarationLine(const std::string& line)
{
  static const std::string type = R"([A-Za-z_][A-Za-z0-9_.\[\], ]*)";
  static const std::regex declaration(
      "(|"
      R"(class [A-Za-z_][A-Za-z0-9_]*\([A-Za-z_][A-Za-z0-9_.]*\):|)"
      R"(  __(parameters|buffers)__ = \[("[^"\\]*", )*\]|)"
      R"(  __annotations__ = \[\]|)"
      R"(  __annotations__\["[^"\\]*"\] = )" + type + "|"
      R"(  [A-Za-z_][A-Za-z0-9_]* : )" + type + ")");
  return std::regex_match(line, declaration);
}

}  // namespace

void checkArchiveHasNoCode(const std::string& path, const char* data, std::size_t size)
{
  try
  {
    caffe2::serialize::PyTorchStreamReader reader(
        std::make_shared<caffe2::serialize::MemoryReadAdapter>(data, static_cast<off_t>(size)));
    for (const std::string& name : reader.getAllRecords())
    {
      if (name.rfind("code/", 0) != 0 || name.size() < 3 || name.compare(name.size() - 3, 3, ".py") != 0)
        continue;
      const auto record = reader.getRecord(name);
      const std::string source(static_cast<const char*>(std::get<0>(record).get()), std::get<1>(record));
      std::istringstream lines(source);
      int number = 0;
      for (std::string line; std::getline(lines, line);)
      {
        ++number;
        while (!line.empty() && (line.back() == ' ' || line.back() == '\r'))
          line.pop_back();
        if (!isDeclarationLine(line))
          throw CheckpointError(path + ": the checkpoint holds TorchScript code (" + name + " line " +
                                std::to_string(number) + ": '" + line.substr(0, 80) +
                                "'): refused, a snake_ddqn checkpoint holds data only");
      }
    }
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(path + ": the checkpoint payload is not a valid archive: " + e.what_without_backtrace());
  }
}

long long checkpointInt(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path)
{
  c10::IValue v;
  if (!archive.try_read(key, v) || !v.isInt())
    throw CheckpointError(path + ": the checkpoint lacks the integer '" + key + "'");
  return v.toInt();
}

double checkpointDouble(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path)
{
  c10::IValue v;
  if (!archive.try_read(key, v) || !v.isDouble())
    throw CheckpointError(path + ": the checkpoint lacks the number '" + key + "'");
  return v.toDouble();
}

std::string checkpointString(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path)
{
  c10::IValue v;
  if (!archive.try_read(key, v) || !v.isString())
    throw CheckpointError(path + ": the checkpoint lacks the text '" + key + "'");
  return v.toStringRef();
}

torch::Tensor checkpointTensor(torch::serialize::InputArchive& archive, const std::string& key, const std::string& path,
                               torch::ScalarType dtype)
{
  torch::Tensor t;
  if (!archive.try_read(key, t, /*is_buffer=*/true) || !t.defined())
    throw CheckpointError(path + ": the checkpoint lacks the tensor '" + key + "'");
  if (t.scalar_type() != dtype || t.dim() != 1)
    throw CheckpointError(path + ": the checkpoint's tensor '" + key + "' has the wrong type or shape");
  return t.contiguous();
}

torch::serialize::InputArchive checkpointSection(torch::serialize::InputArchive& archive, const std::string& key,
                                                 const std::string& path)
{
  torch::serialize::InputArchive section;
  try
  {
    if (!archive.try_read(key, section))
      throw CheckpointError(path + ": the checkpoint has no '" + key + "' section");
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(path + ": the checkpoint's '" + key + "' section cannot be read: " +
                          e.what_without_backtrace());
  }
  return section;
}

std::uint64_t fnv1a64(const char* data, std::size_t size)
{
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i)
  {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

void writeCheckpointFile(const std::string& path, const NetworkShape& shape, torch::serialize::OutputArchive& archive,
                         CheckpointKind kind)
{
  std::ostringstream payload_stream;
  try
  {
    archive.save_to(payload_stream);
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(path + ": cannot serialise the checkpoint: " + e.what_without_backtrace());
  }
  const std::string payload = payload_stream.str();
  std::ostringstream header;
  header << (kind == CheckpointKind::POLICY ? kPolicyMagic : kMagic) << " " << kCheckpointFormatVersion << "\n"
         << "arch " << shape.rows << " " << shape.bins << " " << shape.conv_channels << " " << shape.kernel_size << " "
         << shape.stride << " " << shape.hidden_units << " " << shape.actions << "\n"
         << "payload " << payload.size() << " fnv1a64 " << std::hex << std::setw(16) << std::setfill('0')
         << fnv1a64(payload.data(), payload.size()) << "\n";
  try
  {
    writeFileAtomically(path, header.str() + payload);
  }
  catch (const std::runtime_error& e)
  {
    throw CheckpointError(e.what());
  }
}

NetworkShape readCheckpointFile(const std::string& path, torch::serialize::InputArchive& archive, CheckpointKind* kind)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CheckpointError(path + ": is a directory: expected a checkpoint file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxCheckpointBytes)
    throw CheckpointError(path + ": the file is " + std::to_string(size) + " bytes: expected a checkpoint of at most " +
                          std::to_string(kMaxCheckpointBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CheckpointError(path + ": cannot open the checkpoint (missing or unreadable)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string data = buffer.str();

  std::size_t pos = 0;
  std::string line;
  const bool has_line = nextLine(data, pos, line);
  const bool is_policy = has_line && line.rfind(std::string(kPolicyMagic) + " ", 0) == 0;
  if (!has_line || (!is_policy && line.rfind(std::string(kMagic) + " ", 0) != 0))
    throw CheckpointError(path + ": not a snake_ddqn checkpoint (no '" + kMagic + "' or '" + kPolicyMagic +
                          "' header)");
  if (kind)
    *kind = is_policy ? CheckpointKind::POLICY : CheckpointKind::TRAINING;
  int version = 0;
  {
    std::istringstream v(line.substr(std::strlen(is_policy ? kPolicyMagic : kMagic)));
    if (!(v >> version))
      throw CheckpointError(path + ": corrupt checkpoint header (format version)");
  }
  if (version != kCheckpointFormatVersion)
    throw CheckpointError(path + ": checkpoint format version " + std::to_string(version) + ": expected " +
                          std::to_string(kCheckpointFormatVersion));
  NetworkShape shape;
  {
    std::string word;
    if (!nextLine(data, pos, line))
      throw CheckpointError(path + ": truncated checkpoint header (no architecture line)");
    std::istringstream a(line);
    if (!(a >> word >> shape.rows >> shape.bins >> shape.conv_channels >> shape.kernel_size >> shape.stride >>
          shape.hidden_units >> shape.actions) ||
        word != "arch")
      throw CheckpointError(path + ": corrupt checkpoint header (architecture line '" + line + "')");
  }
  std::uint64_t payload_size = 0;
  std::uint64_t checksum = 0;
  {
    std::string word, algo;
    if (!nextLine(data, pos, line))
      throw CheckpointError(path + ": truncated checkpoint header (no payload line)");
    std::istringstream p(line);
    if (!(p >> word >> payload_size >> algo >> std::hex >> checksum) || word != "payload" || algo != "fnv1a64")
      throw CheckpointError(path + ": corrupt checkpoint header (payload line '" + line + "')");
  }
  const std::uint64_t available = data.size() - pos;
  if (available != payload_size)
    throw CheckpointError(path + ": truncated or padded checkpoint: the payload has " + std::to_string(available) +
                          " bytes, the header says " + std::to_string(payload_size));
  if (fnv1a64(data.data() + pos, payload_size) != checksum)
    throw CheckpointError(path + ": corrupt checkpoint: the payload checksum does not match");
  // torch's loader compiles the TorchScript of the archive and runs methods such as __setstate__: a file
  // whose checksum holds can still have been crafted. Only declarations get through.
  checkArchiveHasNoCode(path, data.data() + pos, payload_size);
  try
  {
    archive.load_from(data.data() + pos, payload_size);
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(path + ": the checkpoint payload cannot be parsed: " + e.what_without_backtrace());
  }
  catch (const std::exception& e)
  {
    throw CheckpointError(path + ": the checkpoint payload cannot be parsed: " + e.what());
  }
  return shape;
}

void checkShape(const std::string& path, const NetworkShape& stored, const NetworkShape& expected)
{
  if (stored != expected)
    throw CheckpointError(path + ": the checkpoint's network (" + stored.describe() +
                          ") differs from the configured one (" + expected.describe() + ")");
}

void checkObservation(const std::string& path, const std::string& stored, const ObservationEncoder& encoder)
{
  if (stored != encoder.name())
    throw CheckpointError(path + ": the checkpoint was trained on the observation '" + stored + "': expected '" +
                          encoder.name() + "' (task: observation)");
}

CheckpointInfo readCheckpointInfo(const std::string& path)
{
  torch::serialize::InputArchive archive;
  return readCheckpointInfo(path, archive);
}

CheckpointInfo readCheckpointInfo(const std::string& path, torch::serialize::InputArchive& archive)
{
  CheckpointInfo info;
  info.path = path;
  info.shape = readCheckpointFile(path, archive, &info.kind);
  info.format_version = kCheckpointFormatVersion;
  try
  {
    torch::serialize::InputArchive meta = checkpointSection(archive, "meta", path);
    static_cast<TrainingState&>(info) = readTrainingState(meta, path);
    if (info.kind == CheckpointKind::POLICY)
    {
      torch::serialize::InputArchive section = checkpointSection(archive, "policy", path);
      PolicyRecord& p = info.policy;
      p.observation = checkpointString(section, "observation", path);
      p.physics_model = checkpointString(section, "physics_model", path);
      p.run_config_yaml = checkpointString(section, "run_config_yaml", path);
      p.source_checkpoint = checkpointString(section, "source_checkpoint", path);
      p.source_fnv1a64 = checkpointString(section, "source_fnv1a64", path);
      p.source_episode = static_cast<int>(checkpointInt(section, "source_episode", path));
      p.exported_utc = checkpointString(section, "exported_utc", path);
      p.note = checkpointString(section, "note", path);
      p.settings_yaml = checkpointString(section, "settings_yaml", path);
      if (p.observation != info.observation)
        throw CheckpointError(path + ": the policy file's observation '" + p.observation +
                              "' differs from its training state's '" + info.observation + "'");
    }
  }
  catch (const c10::Error& e)
  {
    throw CheckpointError(path + ": the checkpoint metadata cannot be read: " + e.what_without_backtrace());
  }
  return info;
}

}  // namespace snake_ddqn
