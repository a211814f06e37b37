// The documentation's links (README: Documentation): every relative link and image of README.md, docs/ and
// bench/ names a file that exists, every #anchor into a Markdown file names one of its headings (GitHub's
// slugs), and the README stays a short guide with the two commands on its first screen.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;

const fs::path kRoot = SNAKE_DDQN_SOURCE_DIR;
const std::size_t kReadmeMaxLines = 300;
const std::size_t kReadmeFirstScreen = 30;  ///< lines

std::string readFile(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> result;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    result.push_back(line);
  return result;
}

/// The text with fenced code blocks blanked and inline code spans removed, line breaks kept, so that what
/// looks like a link inside code is not taken for one.
std::string withoutCode(const std::string& text)
{
  static const std::regex fence(R"(^\s*(```|~~~))");
  static const std::regex code_span("`[^`\n]*`");
  std::string result;
  bool in_fence = false;
  for (const std::string& line : lines(text))
  {
    if (std::regex_search(line, fence))
      in_fence = !in_fence;
    else if (!in_fence)
      result += std::regex_replace(line, code_span, "");
    result += '\n';
  }
  return result;
}

/// GitHub's anchor of a heading: the rendered text in lower case, every character but letters, digits,
/// spaces, '-' and '_' dropped, spaces turned into '-'. Bytes of multi-byte characters are kept.
std::string slug(const std::string& heading)
{
  static const std::regex link(R"(\[([^\]]*)\]\([^)]*\))");
  const std::string text = std::regex_replace(heading, link, "$1");
  std::string result;
  for (const char c : text)
  {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x80 || std::isalnum(u) || c == '-' || c == '_')
      result += static_cast<char>(std::tolower(u));
    else if (c == ' ')
      result += '-';
  }
  return result;
}

/// The anchors of a Markdown text: its ATX headings' slugs (repeats get -1, -2, ... as on GitHub) and
/// explicit <a name|id="..."> anchors.
std::set<std::string> anchors(const std::string& text)
{
  static const std::regex heading(R"(^ {0,3}#{1,6}\s+(.*?)(\s+#+)?\s*$)");
  static const std::regex html_anchor(R"re(<a\s+(?:name|id)\s*=\s*"([^"]+)")re");
  std::set<std::string> result;
  std::map<std::string, int> seen;
  std::smatch match;
  for (const std::string& line : lines(withoutCode(text)))
  {
    if (std::regex_search(line, match, heading))
    {
      const std::string base = slug(match[1]);
      const int repeats = seen[base]++;
      result.insert(repeats == 0 ? base : base + "-" + std::to_string(repeats));
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), html_anchor); it != std::sregex_iterator(); ++it)
      result.insert((*it)[1]);
  }
  return result;
}

/// Every link target of a Markdown text: inline links and images [text](target), reference definitions
/// [name]: target, and <img src="target">.
std::vector<std::string> linkTargets(const std::string& text)
{
  static const std::regex inline_link(R"re(\]\(\s*<?([^()\s>]+)>?(\s+"[^"]*")?\s*\))re");
  static const std::regex reference(R"(^ {0,3}\[[^\]]+\]:\s*<?(\S+?)>?(\s|$))");
  static const std::regex image(R"re(<img\b[^>]*\bsrc\s*=\s*["']([^"']+)["'])re");
  const std::string code_free = withoutCode(text);
  std::vector<std::string> targets;
  for (const std::regex* pattern : { &inline_link, &image })
    for (auto it = std::sregex_iterator(code_free.begin(), code_free.end(), *pattern); it != std::sregex_iterator(); ++it)
      targets.push_back((*it)[1]);
  std::smatch match;
  for (const std::string& line : lines(code_free))
    if (std::regex_search(line, match, reference))
      targets.push_back(match[1]);
  return targets;
}

bool isExternal(const std::string& target)
{
  static const std::regex scheme(R"(^[a-zA-Z][a-zA-Z0-9+.-]*:)");  // http:, https:, mailto:, ...
  return std::regex_search(target, scheme);
}

/// The links of `text`, as if it were the file `file`, that name a missing file or a missing heading;
/// each as "target: reason".
std::vector<std::string> brokenLinks(const fs::path& file, const std::string& text)
{
  std::vector<std::string> broken;
  for (const std::string& target : linkTargets(text))
  {
    if (isExternal(target))
      continue;
    const std::size_t hash = target.find('#');
    const std::string path_part = target.substr(0, hash);
    const std::string anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
    const fs::path resolved = path_part.empty() ? file : file.parent_path() / path_part;
    if (!fs::exists(resolved))
    {
      broken.push_back(target + ": no file " + resolved.lexically_normal().string());
      continue;
    }
    if (anchor.empty() || resolved.extension() != ".md")
      continue;
    static std::map<fs::path, std::set<std::string>> file_anchors;  // read each file once
    const fs::path key = resolved.lexically_normal();
    if (!path_part.empty() && !file_anchors.count(key))
      file_anchors[key] = anchors(readFile(key));
    if (!(path_part.empty() ? anchors(text) : file_anchors[key]).count(anchor))
      broken.push_back(target + ": no heading #" + anchor + " in " + resolved.lexically_normal().string());
  }
  return broken;
}

std::vector<fs::path> documentationFiles()
{
  std::vector<fs::path> files = { kRoot / "README.md" };
  for (const char* folder : { "docs", "bench" })
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder))
      if (entry.is_regular_file() && entry.path().extension() == ".md")
        files.push_back(entry.path());
  return files;
}

TEST(DocLinks, SlugsFollowGitHub)
{
  EXPECT_EQ(slug("Quick start (fresh Debian 12)"), "quick-start-fresh-debian-12");
  EXPECT_EQ(slug("The snake (Bullet 3.24, `btMultiBody`)"), "the-snake-bullet-324-btmultibody");
  EXPECT_EQ(slug("Obstacles: motion planning where the heuristic is not enough"),
            "obstacles-motion-planning-where-the-heuristic-is-not-enough");
  EXPECT_EQ(slug("What did not help on its own (ablation, seed 1)"), "what-did-not-help-on-its-own-ablation-seed-1");
  EXPECT_EQ(slug("snake_ddqn: a [link](x.md) - here"), "snake_ddqn-a-link---here");
  EXPECT_EQ(anchors("# A\n## A\n```\n# not a heading\n```\n### B ##\n"), (std::set<std::string>{ "a", "a-1", "b" }));
}

TEST(DocLinks, TheCheckerFindsBrokenLinks)
{
  const std::string text = "# Here\n"
                           "[fine](README.md) [fine too](docs/) [web](https://example.com/x.md) [mail](mailto:a@b.c)\n"
                           "[gone](no_such_file.md) and ![gone image](docs/no_such.png)\n"
                           "[a heading](README.md#quick-start-fresh-debian-12) [no heading](README.md#no-such-heading)\n"
                           "[this file](#here) [not here](#nowhere) <img src=\"docs/none.png\" width=\"10\">\n"
                           "[a link across\nlines](missing_across.md)\n"
                           "[ref]: missing_reference.md\n"
                           "`[in code](not_checked.md)`\n"
                           "```\n[in a fence](not_checked_either.md)\n```\n";
  const std::vector<std::string> broken = brokenLinks(kRoot / "README.md", text);
  std::string all;
  for (const std::string& b : broken)
    all += b + "\n";
  ASSERT_EQ(broken.size(), 7u) << all;
  for (const char* expected : { "no_such_file.md", "docs/no_such.png", "README.md#no-such-heading", "#nowhere",
                                "docs/none.png", "missing_across.md", "missing_reference.md" })
    EXPECT_NE(all.find(std::string(expected) + ":"), std::string::npos) << expected << " not reported in\n" << all;
}

TEST(DocLinks, EveryRelativeLinkResolves)
{
  const std::vector<fs::path> files = documentationFiles();
  ASSERT_GT(files.size(), 10u);
  std::size_t checked = 0;
  for (const fs::path& file : files)
  {
    const std::string text = readFile(file);
    checked += linkTargets(text).size();
    for (const std::string& broken : brokenLinks(file, text))
      ADD_FAILURE() << fs::relative(file, kRoot).string() << ": " << broken;
  }
  EXPECT_GT(checked, 100u);
}

TEST(DocLinks, ReadmeIsAShortGuideWithTheTwoCommandsFirst)
{
  const std::vector<std::string> readme = lines(readFile(kRoot / "README.md"));
  EXPECT_LE(readme.size(), kReadmeMaxLines);
  for (const char* command : { "scripts/run.sh", "scripts/test.sh" })
  {
    std::size_t first = readme.size();
    for (std::size_t i = 0; i < readme.size() && first == readme.size(); ++i)
      if (readme[i].find(command) != std::string::npos)
        first = i;
    EXPECT_LT(first, kReadmeFirstScreen) << command << " is not on the README's first screen";
  }
}

// Each page of docs/ has a title, says what it holds, links back to the README, and is linked from it.
TEST(DocLinks, EveryDocsPageIsFoundFromTheReadme)
{
  const std::string readme = readFile(kRoot / "README.md");
  const std::vector<std::string> readme_targets = linkTargets(readme);
  const std::set<std::string> linked(readme_targets.begin(), readme_targets.end());
  std::size_t pages = 0;
  for (const auto& entry : fs::directory_iterator(kRoot / "docs"))
  {
    if (!entry.is_regular_file() || entry.path().extension() != ".md")
      continue;
    ++pages;
    const std::string name = entry.path().filename().string();
    const std::vector<std::string> page = lines(readFile(entry.path()));
    ASSERT_GE(page.size(), 3u) << name;
    EXPECT_EQ(page[0].rfind("# ", 0), 0u) << name << " does not start with a title";
    bool links_back = false;
    for (std::size_t i = 1; i < page.size() && i < 6; ++i)
      links_back = links_back || page[i].find("](../README.md)") != std::string::npos;
    EXPECT_TRUE(links_back) << name << " does not link back to the README near its top";
    EXPECT_TRUE(linked.count("docs/" + name)) << name << " is not linked from the README";
  }
  EXPECT_GT(pages, 5u);
}

}  // namespace
