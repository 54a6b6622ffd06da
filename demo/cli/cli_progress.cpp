// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Progress lines on stderr for stages that take long (cli_support.h: progress()).
#include "cli_support.h"

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>

namespace resy_cli {
namespace {

using Clock = std::chrono::steady_clock;

/// A watcher thread that announces the current stage once it has run longer than the delay.
class Progress
{
public:
  static Progress& instance()
  {
    static Progress p;
    return p;
  }

  void begin(const std::string& what)
  {
    std::unique_lock<std::mutex> lock(m_mutex);
    finish(lock);
    if(!m_enabled)
      return;
    m_what = what;
    m_command = state().command;
    m_start = Clock::now();
    m_active = true;
    m_announced = false;
    ++m_generation;
    if(m_delay <= 0.) {
      announce();
      return;
    }
    if(!m_thread.joinable())
      m_thread = std::thread([this] { watch(); });
    m_wake.notify_all();
  }

  void end()
  {
    std::unique_lock<std::mutex> lock(m_mutex);
    finish(lock);
  }

  bool set_enabled(bool enabled)
  {
    std::unique_lock<std::mutex> lock(m_mutex);
    finish(lock);
    const bool previous = m_enabled;
    m_enabled = enabled;
    return previous;
  }

  ~Progress()
  {
    {
      std::unique_lock<std::mutex> lock(m_mutex);
      finish(lock);
      m_stop = true;
    }
    m_wake.notify_all();
    if(m_thread.joinable())
      m_thread.join();
  }

private:
  Progress()
  {
    if(const char* text = std::getenv("RESY_PROGRESS_DELAY")) {
      char* end = nullptr;
      const double d = std::strtod(text, &end);
      if(end != text && d >= 0.)
        m_delay = d;
    }
  }

  void announce()
  {
    std::cerr << "resy " << m_command << ": " << m_what << " ..." << std::endl;
    m_announced = true;
  }

  // ends the current stage (the lock is held)
  void finish(std::unique_lock<std::mutex>&)
  {
    if(m_active && m_announced) {
      const double seconds = std::chrono::duration<double>(Clock::now() - m_start).count();
      std::cerr << "resy " << m_command << ": " << m_what << " done in " << static_cast<long>(seconds * 10. + 0.5) / 10.
                << " s" << std::endl;
    }
    m_active = false;
    ++m_generation;
  }

  void watch()
  {
    std::unique_lock<std::mutex> lock(m_mutex);
    while(!m_stop) {
      if(m_active && !m_announced) {
        const auto generation = m_generation;
        const auto deadline =
            m_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(m_delay));
        if(!m_wake.wait_until(lock, deadline, [&] { return m_stop || m_generation != generation; }))
          announce();
      } else
        m_wake.wait(lock);
    }
  }

  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::thread m_thread;
  double m_delay = 2.;
  bool m_enabled = true;
  bool m_active = false;
  bool m_announced = false;
  bool m_stop = false;
  unsigned long m_generation = 0;
  std::string m_what, m_command;
  Clock::time_point m_start;
};

} // namespace

void progress(const std::string& what) { Progress::instance().begin(what); }

void progress_end() { Progress::instance().end(); }

Progress_silence::Progress_silence()
  : m_previous(Progress::instance().set_enabled(false))
{}

Progress_silence::~Progress_silence() { Progress::instance().set_enabled(m_previous); }

} // namespace resy_cli
