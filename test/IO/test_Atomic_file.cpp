// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Outputs are written beside the destination and renamed over it (issue 20, item 4).
#include "io_test_support.h"

#include <ReSy/Atomic_file.h>
#include <ReSy/IO/write_triangle_soup.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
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
    CHECK(ReSy_test_io::file_bytes(path) == "old"); // not visible before the commit
    REQUIRE(file.commit() == Error_code::OK);
  }
  CHECK(ReSy_test_io::file_bytes(path) == "new");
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
  CHECK(ReSy_test_io::file_bytes(path) == "old");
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
  CHECK(ReSy_test_io::file_bytes(dir + "/real.txt") == "new");
  CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{"link.txt", "real.txt"});
  if(std::filesystem::exists("/dev/null"))
    CHECK(ReSy::write_file_atomically("/dev/null", "discarded") == Error_code::OK);
}

TEST_CASE("write_triangle_soup: a write beyond a file size limit fails and keeps the previous file", "[unit]")
{
  // about 200 kB of OFF text; the child may write 4 kB
  const ReSy::Triangle_soup soup = ReSy_test::grid_surface("torus", 60, 60);
  for(const std::string name : {"mesh.off", "mesh.obj", "mesh.ply"}) {
    INFO(name);
    const std::string dir = fresh_folder(), path = dir + "/" + name;
    put_file(path, "the previous file");
    const int result = ReSy_test::run_with_file_size_limit(4096, [&] {
      return static_cast<int>(ReSy::write_triangle_soup(path, soup));
    });
    CHECK(result == static_cast<int>(Error_code::ERROR_CANNOT_WRITE_FILE));
    CHECK(ReSy_test_io::file_bytes(path) == "the previous file");
    CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{name});
    // and with no previous file, nothing at all is left
    std::filesystem::remove(path);
    CHECK(ReSy_test::run_with_file_size_limit(4096, [&] { return static_cast<int>(ReSy::write_triangle_soup(path, soup)); }) ==
          static_cast<int>(Error_code::ERROR_CANNOT_WRITE_FILE));
    CHECK(ReSy_test::folder_entries(dir).empty());
    // without the limit the same write succeeds (the limit is what failed)
    CHECK(ReSy::write_triangle_soup(path, soup) == Error_code::OK);
  }
}

TEST_CASE("write_triangle_soup: a stream in a named format gives the bytes of the file", "[unit]")
{
  const ReSy::Triangle_soup soup = ReSy_test::grid_surface("mobius", 5, 3);
  for(const auto& [name, format] : std::vector<std::pair<std::string, ReSy::Mesh_format>>{
        {"a.off", ReSy::Mesh_format::OFF}, {"a.obj", ReSy::Mesh_format::OBJ}, {"a.ply", ReSy::Mesh_format::PLY_ASCII}}) {
    INFO(name);
    const std::string path = fresh_folder() + "/" + name;
    REQUIRE(ReSy::write_triangle_soup(path, soup) == Error_code::OK);
    std::ostringstream stream;
    REQUIRE(ReSy::write_triangle_soup(stream, format, soup) == Error_code::OK);
    CHECK(stream.str() == ReSy_test_io::file_bytes(path));
  }
  std::ostringstream stream;
  CHECK(ReSy::write_triangle_soup(stream, ReSy::Mesh_format::STL_BINARY, soup) == Error_code::ERROR_UNKNOWN_FORMAT);
}
