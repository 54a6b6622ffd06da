// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/Error_code.h>

#include <catch2/catch.hpp>

#include <set>
#include <string>

TEST_CASE("Error_code: every value has its own message, name and exit code", "[unit][core]")
{
  std::set<std::string> messages, names;
  std::set<int> codes;
  const int last = static_cast<int>(ReSy::Error_code::ERROR_NOT_CONVERGED);
  for(int i = 0; i <= last; ++i) {
    const auto code = static_cast<ReSy::Error_code>(i);
    const std::string message = ReSy::get_error_message(code), name = ReSy::get_error_name(code);
    INFO(i << " " << name);
    CHECK(message != "unknown error");
    CHECK(name != "ERROR_UNKNOWN");
    CHECK(message.find('\n') == std::string::npos);
    CHECK(messages.insert(message).second);
    CHECK(names.insert(name).second);
    CHECK(codes.insert(ReSy::exit_code(code)).second);
    // 0 is success; 1 and 2 are the tool's internal and usage errors.
    CHECK((i == 0) == (ReSy::exit_code(code) == 0));
    if(i > 0) {
      CHECK(ReSy::exit_code(code) > 2);
      CHECK(name.rfind("ERROR_", 0) == 0);
    }
  }
  CHECK(std::string(ReSy::get_error_name(static_cast<ReSy::Error_code>(last + 1))) == "ERROR_UNKNOWN");
}

TEST_CASE("Error_detail: internal::fail fills the detail only when given and returns the code", "[unit][core]")
{
  ReSy::Error_detail detail;
  CHECK(ReSy::internal::fail(ReSy::Error_code::ERROR_MALFORMED_FILE, &detail, "bad token", 12) ==
        ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(detail.message == "bad token");
  CHECK(detail.line == 12);
  CHECK(ReSy::internal::fail(ReSy::Error_code::ERROR_EMPTY_MESH, nullptr, "ignored") ==
        ReSy::Error_code::ERROR_EMPTY_MESH);
}
