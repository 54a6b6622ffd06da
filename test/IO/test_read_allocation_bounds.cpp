// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// A header may claim anything: the readers must not allocate for it more than the file can hold.
// The global operator new of this test executable records the largest single request.
#include "io_test_support.h"

#include <ReSy/IO/read_triangle_soup.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define RESY_TEST_SANITIZER_HOOKS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RESY_TEST_SANITIZER_HOOKS 1
#endif
#endif

#ifdef RESY_TEST_SANITIZER_HOOKS
// declared in <sanitizer/allocator_interface.h>, which not every compiler installs
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
#endif

namespace {

std::atomic<std::size_t> largest_allocation{0};

void record_allocation(std::size_t n)
{
  std::size_t seen = largest_allocation.load(std::memory_order_relaxed);
  while(n > seen && !largest_allocation.compare_exchange_weak(seen, n, std::memory_order_relaxed)) {
  }
}

} // namespace

#ifdef RESY_TEST_SANITIZER_HOOKS
// AddressSanitizer owns operator new and checks that new/delete pairs match; it offers hooks instead
namespace {
void on_malloc(const volatile void*, std::size_t n) { record_allocation(n); }
void on_free(const volatile void*) {}
const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(&on_malloc, &on_free);
} // namespace
#else
void* operator new(std::size_t n)
{
  record_allocation(n);
  if(void* p = std::malloc(n == 0 ? 1 : n))
    return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  record_allocation(n);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& tag) noexcept { return ::operator new(n, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

using ReSy::Error_code;
using ReSy::Mesh_format;

namespace {

/// the code of reading `bytes` from memory, and the largest allocation made meanwhile
std::pair<Error_code, std::size_t> read_measured(const std::string& bytes, Mesh_format format)
{
  ReSy::Triangle_soup soup;
  ReSy::Read_report report;
  largest_allocation = 0;
  const Error_code code = ReSy::read_triangle_soup_from_buffer(bytes.data(), bytes.size(), format, soup, report);
  return {code, largest_allocation.load()};
}

constexpr std::size_t small_allocation = 64 * 1024;

} // namespace

TEST_CASE("read_triangle_soup_from_buffer: claims beyond the file allocate nothing large", "[unit][hostile]")
{
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 10000000\nproperty list uchar int vertex_indices\n";
  const std::string kilobyte(1000, '\0');
  largest_allocation = 0;
  {
    const std::vector<char> probe(1 << 20);
    REQUIRE(largest_allocation.load() >= probe.size()); // the counter sees allocations
  }
  {
    const auto [code, largest] = read_measured("ply\nformat binary_little_endian 1.0\nelement vertex 10000000\n" + xyz +
                                                   faces + "end_header\n" + kilobyte,
                                               Mesh_format::PLY_ASCII);
    CHECK(code == Error_code::ERROR_TRUNCATED_FILE);
    CHECK(largest < small_allocation);
  }
  {
    // a plausible header for 10^7 faces followed by 1 kB: nothing beyond what 1 kB can hold
    std::string body;
    for(int i = 0; i < 9; ++i)
      ReSy_test_io::put(body, float(i % 3 == 0));
    const auto [code, largest] = read_measured("ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz +
                                                   faces + "end_header\n" + body + kilobyte,
                                               Mesh_format::PLY_ASCII);
    CHECK(code == Error_code::ERROR_TRUNCATED_FILE);
    CHECK(largest < small_allocation);
  }
  {
    const auto [code, largest] =
        read_measured("ply\nformat ascii 1.0\nelement vertex 10000000\n" + xyz + faces + "end_header\n0 0 0\n1 0 0\n",
                      Mesh_format::PLY_ASCII);
    CHECK(code == Error_code::ERROR_TRUNCATED_FILE);
    CHECK(largest < small_allocation);
  }
  {
    const auto [code, largest] =
        read_measured("OFF\n10000000 10000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", Mesh_format::OFF);
    CHECK(code == Error_code::ERROR_TRUNCATED_FILE);
    CHECK(largest < small_allocation);
  }
  {
    std::string stl(80, ' ');
    ReSy_test_io::put(stl, std::uint32_t(10000000));
    stl += kilobyte;
    const auto [code, largest] = read_measured(stl, Mesh_format::STL_ASCII);
    CHECK(code == Error_code::ERROR_TRUNCATED_FILE);
    CHECK(largest < small_allocation);
  }
  {
    // a polygon claiming 10^9 corners on a short line
    const auto [code, largest] = read_measured("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n", Mesh_format::OFF);
    CHECK(code == Error_code::ERROR_MALFORMED_FILE);
    CHECK(largest < small_allocation);
  }
  {
    // an element without properties takes no bytes, whatever its count
    const auto [code, largest] =
        read_measured("ply\nformat binary_little_endian 1.0\nelement ghost 18446744073709551615\nend_header\n",
                      Mesh_format::PLY_ASCII);
    CHECK(code == Error_code::ERROR_EMPTY_MESH);
    CHECK(largest < small_allocation);
  }
}

TEST_CASE("read_triangle_soup: a header claiming 10^12 vertices fails before allocating", "[unit][hostile]")
{
  const auto [code, largest] = read_measured("OFF\n1000000000000 1000000000000 0\n", Mesh_format::OFF);
  CHECK(code == Error_code::ERROR_SIZE_LIMIT);
  CHECK(largest < small_allocation);
  const auto [ply_code, ply_largest] = read_measured(
      "ply\nformat binary_big_endian 1.0\nelement vertex 1000000000000\nproperty double x\nproperty double y\n"
      "property double z\nend_header\n",
      Mesh_format::PLY_ASCII);
  CHECK(ply_code == Error_code::ERROR_SIZE_LIMIT);
  CHECK(ply_largest < small_allocation);
}
