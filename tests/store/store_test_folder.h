#pragma once

// The store tests' fixture: a fresh folder of their own per test, under the temporary folder,
// named after the test and the process, removed afterwards (made writable first: some tests
// take the owner's write permission away).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace acrl::store {

class StoreTestFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = std::filesystem::temp_directory_path() /
            ("acrl-store-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(m_dir);
    std::filesystem::create_directories(m_dir);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::permissions(m_dir, std::filesystem::perms::owner_all, ec);
    std::filesystem::remove_all(m_dir, ec);
  }
  std::string file(const std::string& name) const { return (m_dir / name).string(); }
  std::filesystem::path m_dir;
};

}  // namespace acrl::store
