#include "snake_ddqn/common/csv_log.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace snake_ddqn
{
CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns)
  : path_(path), columns_(columns.size())
{
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i)
    header += (i ? "," : "") + columns[i];
  // Rows appended to a file of other columns would be misread: refuse it (a run of another version). Only a
  // regular file holds a header, and only as many bytes as ours are read (a device such as /dev/full reads
  // zeros without end).
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > 0 && !ec)
  {
    std::ifstream existing(path, std::ios::binary);
    std::string first(header.size() + 1, '\0');
    existing.read(&first[0], static_cast<std::streamsize>(first.size()));
    first.resize(static_cast<std::size_t>(existing.gcount()));
    if (first != header + "\n")
      throw std::runtime_error(path + ": its columns are '" + first.substr(0, first.find('\n')) + "': expected '" +
                               header + "' (a log written by another version of snake_ddqn: start a new run)");
  }
  file_ = std::fopen(path.c_str(), "a");
  if (!file_)
    throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  std::fseek(file_, 0, SEEK_END);
  if (std::ftell(file_) == 0)
    std::fprintf(file_, "%s\n", header.c_str());
}

CsvLog::~CsvLog()
{
  if (file_)
    std::fclose(file_);
}

void CsvLog::row(const std::vector<double>& values)
{
  row(values.data(), values.size());
}

void CsvLog::row(const double* values, std::size_t count)
{
  if (count != columns_)
    throw std::invalid_argument(path_ + ": a row of " + std::to_string(count) + " values for " +
                                std::to_string(columns_) + " columns");
  for (std::size_t i = 0; i < count; ++i)
  {
    const double v = values[i];
    const char* sep = i ? "," : "";
    if (std::isnan(v))
      std::fprintf(file_, "%snan", sep);
    else if (v == std::floor(v) && std::abs(v) < 1e15)
      std::fprintf(file_, "%s%.0f", sep, v);
    else
      std::fprintf(file_, "%s%.9g", sep, v);
  }
  std::fputc('\n', file_);
}

void CsvLog::flush()
{
  if (std::fflush(file_) != 0 || std::ferror(file_))
  {
    const std::string why = std::strerror(errno);
    std::clearerr(file_);
    throw std::runtime_error(path_ + ": writing failed: " + why);
  }
}

void CsvLog::sync()
{
  flush();
  if (::fsync(::fileno(file_)) != 0)
    throw std::runtime_error(path_ + ": flushing to disk failed: " + std::strerror(errno));
}

}  // namespace snake_ddqn
