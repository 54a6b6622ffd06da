// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/design_io.h>

#include <ReSy/IO/write_triangle_soup.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace ReSy {

namespace {

// A fresh name in the folder of `path` keeping its extension (the writer chooses the format by it).
std::string temporary_name(const std::string& path)
{
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path p(path);
  const std::string name = "." + p.stem().string() + ".resy-tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++) + p.extension().string();
  return (p.parent_path() / name).string();
}

Error_code rename_over(const std::string& temporary, const std::string& path, Error_detail* detail)
{
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot rename " + temporary + " to " + path);
  }
  return Error_code::OK;
}

} // namespace

bool is_same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) {
    const bool same = std::filesystem::equivalent(a, b, ec);
    if(!ec)
      return same;
  }
  const auto na = std::filesystem::weakly_canonical(a, ec);
  const auto nb = std::filesystem::weakly_canonical(b, ec);
  return !ec && na == nb;
}

Error_code check_output_path(const std::string& output, const std::vector<std::string>& inputs, Error_detail* detail)
{
  for(const auto& input : inputs)
    if(!input.empty() && is_same_file(output, input))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "the output " + output + " would overwrite the input " + input);
  return Error_code::OK;
}

Error_code write_soup_atomically(const std::string& path, const Triangle_soup& soup, Error_detail* detail)
{
  const std::string temporary = temporary_name(path);
  if(const Error_code status = write_triangle_soup(temporary, soup); status != Error_code::OK) {
    std::remove(temporary.c_str());
    return internal::fail(status, detail, "cannot write " + path);
  }
  return rename_over(temporary, path, detail);
}

Error_code write_text_atomically(const std::string& path, const std::string& text, Error_detail* detail)
{
  const std::string temporary = temporary_name(path);
  {
    std::ofstream out(temporary, std::ios::binary);
    if(!out)
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot open " + temporary + " for writing");
    out << text;
    out.flush();
    if(!out) {
      out.close();
      std::remove(temporary.c_str());
      return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "writing " + temporary + " failed");
    }
  }
  return rename_over(temporary, path, detail);
}

} // namespace ReSy
