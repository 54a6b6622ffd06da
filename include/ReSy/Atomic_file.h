// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_ATOMIC_FILE_H
#define RESY_ATOMIC_FILE_H

#include <ReSy/Error_code.h>

#include <string>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A file written under a temporary name and then renamed over its destination, so that a reader
 * sees either the old file or the complete new one, never a truncated one (a full disk, a size
 * limit, a crash, an error in the writer). The temporary file lies in the destination's folder, so
 * the rename stays on one file system and replaces the destination atomically (POSIX `rename`).
 * If `commit()` is not reached or fails, the temporary file is removed and the destination is left
 * as it was.
 *
 * Usage: open `temporary_path()` with any writer, close it, check that every write succeeded, then
 * call `commit()`.
 *
 * A destination that is a symbolic link keeps the link: the file it names is replaced. A
 * destination that exists and is neither a regular file nor a folder (a device such as
 * `/dev/stdout`, a pipe) is written in place: there is nothing to rename, and nothing is removed on
 * failure.
 *
 * \warning the new file is a new inode: hard links to the old file keep the old content, and the
 * new file gets the default permissions, not those of the old one.
 */
class Atomic_file
{
public:
  /// prepares to write `path`; nothing is created yet
  explicit Atomic_file(std::string path);
  Atomic_file(const Atomic_file&) = delete;
  Atomic_file& operator=(const Atomic_file&) = delete;
  /// removes the temporary file unless `commit()` succeeded
  ~Atomic_file();

  /// the destination
  const std::string& path() const { return m_path; }
  /// where to write: `DIR/.NAME.resy-tmp-XXXXXXXXXXXX` beside the destination `DIR/NAME` (the
  /// destination itself when it is written in place)
  const std::string& temporary_path() const { return m_temporary; }

  /// renames the temporary file over the destination; on failure removes it and returns
  /// `ERROR_CANNOT_WRITE_FILE` (with the reason in `detail`)
  Error_code commit(Error_detail* detail = nullptr);
  /// removes the temporary file now (what the destructor does when `commit()` was not called)
  void discard();

private:
  std::string m_path;
  std::string m_temporary;
  std::string m_target; // the file renamed over: `m_path`, or what it links to
  bool m_direct = false;
  bool m_done = false;
};

/// writes `content` to `path` through an `Atomic_file`
/// \returns `OK` or `ERROR_CANNOT_WRITE_FILE` (the destination is then unchanged)
Error_code write_file_atomically(const std::string& path, const std::string& content, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_ATOMIC_FILE_H
