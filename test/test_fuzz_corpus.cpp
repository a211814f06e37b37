// Replays every input of test/fuzz_corpus/ (the seeds of scripts/fuzz_config.sh and the crashes it found)
// through the fuzzer's function: each must end in a config or a ConfigError, nothing else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_config_input.h"

TEST(FuzzCorpus, EveryInputEndsInAConfigOrAConfigError)
{
  const std::filesystem::path dir = std::filesystem::path(SNAKE_DDQN_SOURCE_DIR) / "test" / "fuzz_corpus";
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
  {
    if (!entry.is_regular_file())
      continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(snake_ddqn::fuzzConfigText(text.str()));
    ++inputs;
  }
  EXPECT_GE(inputs, 5);
}
