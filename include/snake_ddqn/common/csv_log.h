// A small CSV file writer for the training logs (episodes.csv, steps.csv).
#ifndef SNAKE_DDQN_COMMON_CSV_LOG_H
#define SNAKE_DDQN_COMMON_CSV_LOG_H

#include <cstdio>
#include <string>
#include <vector>

namespace snake_ddqn
{
/// Appends rows of numbers to a CSV file; writes the header line only when the file is new or empty, so a
/// resumed run continues the same file. Numbers are written with full precision; NaN as "nan".
class CsvLog
{
public:
  /// Opens (creating) `path` for appending. Throws std::runtime_error naming the path when it cannot.
  CsvLog(const std::string& path, const std::vector<std::string>& columns);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  /// One row; `values.size()` must equal the column count (std::invalid_argument otherwise).
  void row(const std::vector<double>& values);
  /// Same, from a fixed array, without allocating.
  void row(const double* values, std::size_t count);
  /// Hands the buffered rows to the kernel (they survive a kill -9). Throws std::runtime_error naming the path
  /// when a write failed (a full disk, an I/O error), so that no row is lost silently.
  void flush();
  /// flush(), then fsync: the rows survive a power loss too.
  void sync();
  const std::string& path() const { return path_; }

private:
  std::string path_;
  std::size_t columns_;
  std::FILE* file_ = nullptr;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_CSV_LOG_H
