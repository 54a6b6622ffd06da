// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/Atomic_file.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <system_error>
#include <utility>

namespace ReSy {

namespace {

// A name no other writer uses at the same time: a per-process random value and a counter (two
// threads or two processes writing the same destination get different temporary files).
std::string unique_suffix()
{
  static const std::uint64_t process_salt = [] {
    std::random_device device;
    const auto ticks = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    return (static_cast<std::uint64_t>(device()) << 32) ^ static_cast<std::uint64_t>(device()) ^ ticks;
  }();
  static std::atomic<std::uint64_t> counter{0};
  std::uint64_t h = process_salt + 0x9e3779b97f4a7c15ull * (++counter);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 29;
  static const char digits[] = "0123456789abcdef";
  std::string s(12, '0');
  for(char& c : s) {
    c = digits[h & 15];
    h >>= 4;
  }
  return s;
}

} // namespace

Atomic_file::Atomic_file(std::string path)
  : m_path(std::move(path))
{
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path destination(m_path);
  const fs::file_status status = fs::status(destination, ec); // follows symbolic links
  if(!ec && fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status)) {
    // a device, a pipe or a socket (/dev/stdout, a FIFO): written in place, there is nothing to rename
    m_direct = true;
    m_temporary = m_path;
    return;
  }
  // through a symbolic link the file it names is replaced, and the link stays
  if(fs::is_symlink(fs::symlink_status(destination, ec))) {
    const fs::path resolved = fs::weakly_canonical(destination, ec);
    if(!ec)
      destination = resolved;
  }
  const fs::path name = "." + destination.filename().string() + ".resy-tmp-" + unique_suffix();
  m_temporary = (destination.parent_path() / name).string();
  m_target = destination.string();
}

Atomic_file::~Atomic_file() { discard(); }

void Atomic_file::discard()
{
  if(m_done)
    return;
  m_done = true;
  if(m_direct)
    return;
  std::error_code ignored;
  std::filesystem::remove(m_temporary, ignored);
}

Error_code Atomic_file::commit(Error_detail* detail)
{
  if(m_done)
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "the file was already committed or discarded");
  if(m_direct) {
    m_done = true;
    return Error_code::OK;
  }
  std::error_code ec;
  std::filesystem::rename(m_temporary, m_target, ec);
  if(ec) {
    discard();
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail,
                          "cannot rename the written file into place: " + ec.message());
  }
  m_done = true;
  return Error_code::OK;
}

Error_code write_file_atomically(const std::string& path, const std::string& content, Error_detail* detail)
{
  Atomic_file file(path);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(file.temporary_path().c_str(), "wb"), &std::fclose);
  if(!out)
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot create a file in the output folder");
  const bool written = std::fwrite(content.data(), 1, content.size(), out.get()) == content.size();
  const bool closed = std::fclose(out.release()) == 0;
  if(!written || !closed)
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "write error (disk full or a file size limit?)");
  return file.commit(detail);
}

} // namespace ReSy
