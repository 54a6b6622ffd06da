// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Outputs are written beside the destination and renamed over it (issue 20, item 4).
#include "test_data.h"

#include <ReSy/Atomic_file.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using ReSy::Error_code;

namespace {

std::string fresh_folder()
{
  const std::string dir = ReSy_test::temporary_path("_dir");
  std::filesystem::create_directories(dir);
  return dir;
}

void put_file(const std::string& path, const std::string& content) { std::ofstream(path, std::ios::binary) << content; }

std::string file_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace

TEST_CASE("Atomic_file: commit replaces the destination and leaves nothing else", "[unit]")
{
  const std::string dir = fresh_folder(), path = dir + "/out.txt";
  put_file(path, "old");
  {
    ReSy::Atomic_file file(path);
    CHECK(file.path() == path);
    CHECK(file.temporary_path() != path);
    CHECK(std::filesystem::path(file.temporary_path()).parent_path() == std::filesystem::path(path).parent_path());
    put_file(file.temporary_path(), "new");
    CHECK(file_bytes(path) == "old"); // not visible before the commit
    REQUIRE(file.commit() == Error_code::OK);
  }
  CHECK(file_bytes(path) == "new");
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"out.txt"});
}

TEST_CASE("Atomic_file: without a commit the destination keeps its content and the folder is clean", "[unit]")
{
  const std::string dir = fresh_folder(), path = dir + "/out.txt";
  put_file(path, "old");
  {
    ReSy::Atomic_file file(path);
    put_file(file.temporary_path(), "half writ");
  }
  CHECK(file_bytes(path) == "old");
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"out.txt"});
  // a destination that cannot be renamed over (a folder) fails and cleans up
  std::filesystem::create_directories(dir + "/sub");
  ReSy::Error_detail detail;
  CHECK(ReSy::write_file_atomically(dir + "/sub", "x", &detail) == Error_code::ERROR_CANNOT_WRITE_FILE);
  CHECK_FALSE(detail.message.empty());
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"out.txt", "sub"});
  CHECK(ReSy::write_file_atomically("/nonexistent/dir/x.txt", "x") == Error_code::ERROR_CANNOT_WRITE_FILE);
}

TEST_CASE("Atomic_file: a symbolic link keeps its target, a device is written in place", "[unit]")
{
  const std::string dir = fresh_folder();
  put_file(dir + "/real.txt", "old");
  std::filesystem::create_symlink("real.txt", dir + "/link.txt");
  REQUIRE(ReSy::write_file_atomically(dir + "/link.txt", "new") == Error_code::OK);
  CHECK(std::filesystem::is_symlink(dir + "/link.txt"));
  CHECK(file_bytes(dir + "/real.txt") == "new");
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"link.txt", "real.txt"});
  if(std::filesystem::exists("/dev/null"))
    CHECK(ReSy::write_file_atomically("/dev/null", "discarded") == Error_code::OK);
}
