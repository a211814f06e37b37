#include "snake_ddqn/agent/policy_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/agent/q_network.h"

namespace snake_ddqn
{
namespace
{
std::string utcNow()
{
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string fileFnv1a64(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string data = buffer.str();
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << fnv1a64(data.data(), data.size());
  return hex.str();
}

/// The run config of an export with the checkpoint's own agent and training sections.
std::string runConfigWithTrainingSections(const PolicyExport& e, const std::string& config_yaml)
{
  YAML::Node run;
  try
  {
    run = YAML::Load(e.run_config_yaml);
  }
  catch (const YAML::Exception& ex)
  {
    throw ConfigError(e.checkpoint + ": the run config of the export is not YAML: " + ex.what());
  }
  if (!run.IsMap())
    throw ConfigError(e.checkpoint + ": the run config of the export is not a YAML mapping");
  try
  {
    const YAML::Node ddqn = YAML::Load(config_yaml);
    if (ddqn.IsMap() && ddqn["agent"] && ddqn["training"])
    {
      run["agent"] = ddqn["agent"];
      run["training"] = ddqn["training"];
    }
  }
  catch (const YAML::Exception& ex)
  {
    throw CheckpointError(e.checkpoint + ": the checkpoint's config_yaml is not YAML: " + ex.what());
  }
  YAML::Emitter out;
  out << run;
  return std::string(out.c_str()) + "\n";
}

bool sameScalar(const std::string& a, const std::string& b)
{
  if (a == b)
    return true;
  // 1 and 1.0 are the same number (rosparam YAML writes either).
  std::istringstream sa(a), sb(b);
  double x = 0.0, y = 0.0;
  return (sa >> x) && sa.eof() && (sb >> y) && sb.eof() && x == y;
}

void collectDifferences(const YAML::Node& trained, const YAML::Node& now, const std::string& key,
                        std::vector<std::string>& out)
{
  if (!now.IsDefined() || !trained.IsDefined())
    return;  // a setting only one version of the code has
  if (trained.IsMap() && now.IsMap())
  {
    for (const auto& entry : trained)
    {
      const std::string name = entry.first.as<std::string>();
      collectDifferences(entry.second, now[name], key + "." + name, out);
    }
    return;
  }
  if (trained.IsSequence() && now.IsSequence() && trained.size() == now.size())
  {
    for (std::size_t i = 0; i < trained.size(); ++i)
      collectDifferences(trained[i], now[i], key + "[" + std::to_string(i) + "]", out);
    return;
  }
  if (trained.IsScalar() && now.IsScalar() && sameScalar(trained.Scalar(), now.Scalar()))
    return;
  YAML::Emitter a, b;
  a << YAML::Flow << trained;
  b << YAML::Flow << now;
  out.push_back(key + ": " + a.c_str() + " at training, " + b.c_str() + " now");
}

}  // namespace

std::string physicsModelName(const RunConfig& run)
{
  if (run.model_file.empty())
    return "default";
  const std::filesystem::path file(run.model_file);
  const std::filesystem::path models = std::filesystem::path(run.config_dir) / "models";
  std::error_code ec;
  // Lexically too: a run_config.yaml of another machine names paths that need not exist here.
  if (std::filesystem::equivalent(file.parent_path(), models, ec) ||
      file.parent_path().lexically_normal() == models.lexically_normal())
    return file.stem().string();
  return run.model_file;
}

CheckpointInfo exportPolicy(const PolicyExport& e)
{
  torch::serialize::InputArchive archive;
  const CheckpointInfo source = readCheckpointInfo(e.checkpoint, archive);
  if (source.kind == CheckpointKind::POLICY)
    throw CheckpointError(e.checkpoint + ": is a policy file already: expected a training checkpoint (a run's "
                                         "best.pt or latest.pt)");
  if (!e.observation.empty() && source.observation != e.observation)
    throw CheckpointError(e.checkpoint + ": the checkpoint was trained on the observation '" + source.observation +
                          "' but the run config's task has '" + e.observation +
                          "' (task: observation): give the training's --overrides");
  const std::string run_config_yaml = runConfigWithTrainingSections(e, source.config_yaml);

  QNetwork net(source.shape);
  torch::serialize::OutputArchive out, online_out, meta, policy;
  try
  {
    torch::serialize::InputArchive online = checkpointSection(archive, "online", e.checkpoint);
    loadParameters(*net, online, e.checkpoint + " (online net)");
  }
  catch (const c10::Error& ex)
  {
    throw CheckpointError(e.checkpoint + ": the online network cannot be read: " + ex.what_without_backtrace());
  }
  saveParameters(*net, online_out);
  out.write("online", online_out);

  TrainingState state = source;
  state.replay_size = 0;  // no replay memory in a policy file
  state.replay_next_slot = -1;
  writeTrainingState(state, meta);
  out.write("meta", meta);

  const auto text = [&policy](const char* key, const std::string& value) { policy.write(key, c10::IValue(value)); };
  text("observation", source.observation);
  text("physics_model", e.physics_model);
  text("run_config_yaml", run_config_yaml);
  text("source_checkpoint", std::filesystem::path(e.checkpoint).filename().string());
  text("source_fnv1a64", fileFnv1a64(e.checkpoint));
  policy.write("source_episode", c10::IValue(static_cast<std::int64_t>(source.episode)));
  text("exported_utc", e.exported_utc.empty() ? utcNow() : e.exported_utc);
  text("note", e.note);
  text("settings_yaml", "");
  out.write("policy", policy);

  writeCheckpointFile(e.output, source.shape, out, CheckpointKind::POLICY);
  return readCheckpointInfo(e.output);
}

std::vector<std::string> physicsDifferences(const CheckpointInfo& info, const RunConfig& run)
{
  std::vector<std::string> out;
  if (info.kind != CheckpointKind::POLICY || info.policy.run_config_yaml.empty())
    return out;
  YAML::Node trained;
  try
  {
    trained = YAML::Load(info.policy.run_config_yaml);
  }
  catch (const YAML::Exception& e)
  {
    throw CheckpointError(info.path + ": the policy file's run_config_yaml is not YAML: " + e.what());
  }
  // Through text, like the file's: the same number reads back the same way on both sides.
  const YAML::Node now = YAML::Load(run.describe());
  for (const char* section : { "snake", "gaits" })
    collectDifferences(trained[section], now[section], section, out);
  return out;
}

void checkSensing(const std::string& path, const std::string& trained, const std::string& now)
{
  if (trained.empty() || trained == now)
    return;
  std::vector<std::string> differences;
  try
  {
    const YAML::Node a = YAML::Load(trained), b = YAML::Load(now);
    // Every section either record has (sensingRecordOf writes them), those of the training's first.
    std::vector<std::string> keys;
    for (const YAML::Node& record : { a, b })
      for (const auto& entry : record)
        if (std::find(keys.begin(), keys.end(), entry.first.as<std::string>()) == keys.end())
          keys.push_back(entry.first.as<std::string>());
    for (const std::string& key : keys)
    {
      if (a[key].IsDefined() != b[key].IsDefined())
        differences.push_back(key + (a[key].IsDefined() ? ": at training, none now" : ": none at training"));
      else
        collectDifferences(a[key], b[key], key, differences);
    }
  }
  catch (const YAML::Exception& e)
  {
    throw CheckpointError(path + ": the checkpoint's sensing record is not YAML: " + e.what());
  }
  std::ostringstream msg;
  msg << path << ": the policy was trained to see through another sensing (";
  if (differences.empty())
    msg << "'" << trained << "' at training, '" << now << "' now";
  for (std::size_t i = 0; i < differences.size(); ++i)
    msg << (i ? "; " : "") << differences[i];
  msg << "): expected the camera and detector it was trained with (its run_config.yaml's camera section)";
  throw CheckpointError(msg.str());
}

std::string physicsMismatchWarning(const CheckpointInfo& info, const RunConfig& run)
{
  const std::vector<std::string> differences = physicsDifferences(info, run);
  if (differences.empty())
    return "";
  std::ostringstream msg;
  msg << info.path << ": the policy was trained with the physics model '" << info.policy.physics_model
      << "', and " << differences.size() << " physics setting" << (differences.size() == 1 ? "" : "s")
      << " differ now (";
  const std::size_t shown = std::min<std::size_t>(differences.size(), 3);
  for (std::size_t i = 0; i < shown; ++i)
    msg << (i ? "; " : "") << differences[i];
  if (shown < differences.size())
    msg << "; ...";
  msg << "): its results will not be the trained ones";
  if (info.policy.physics_model != "default")
    msg << "; select it with model:=" << info.policy.physics_model << " (--model " << info.policy.physics_model
        << ")";
  return msg.str();
}

}  // namespace snake_ddqn
