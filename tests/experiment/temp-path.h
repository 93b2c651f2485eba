// A fresh path per test for database and sweep files (removed with its WAL
// and shared-memory siblings), so tests never see each other's files.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace swarmnet::results::testing {

class TempPath {
 public:
  explicit TempPath(const std::string& suffix) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (std::filesystem::path(::testing::TempDir()) /
             ("swarmnet-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
              std::to_string(getpid()) + suffix))
                .string();
    Remove();
  }
  ~TempPath() { Remove(); }
  TempPath(const TempPath&) = delete;
  TempPath& operator=(const TempPath&) = delete;
  const std::string& str() const { return path_; }

 private:
  void Remove() {
    std::error_code ec;
    for (const char* ext : {"", "-wal", "-shm", "-journal"})
      std::filesystem::remove(path_ + ext, ec);
  }
  std::string path_;
};

}  // namespace swarmnet::results::testing
