// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy serve: spawned from the test, spoken to over loopback with raw HTTP/1.1 requests.
#include "view_test_support.h"

#include <ReSy/Error_code.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>

#include <chrono>
#include <set>
#include <thread>

using namespace ReSy_view_test;

namespace {

/// a `resy serve` process started from the test, with its stdout on a pipe
struct Server_process
{
  pid_t pid = -1;
  int port = 0;
  Json started;
  std::string stderr_path;

  Server_process(const fs::path& dir, const fs::path& cwd, const std::vector<std::string>& extra)
  {
    int out[2];
    REQUIRE(::pipe(out) == 0);
    stderr_path = ReSy_test::temporary_path("-serve.err");
    pid = ::fork();
    REQUIRE(pid >= 0);
    if(pid == 0) {
      ::dup2(out[1], 1);
      const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(err, 2);
      ::close(out[0]);
      if(::chdir(cwd.c_str()) != 0)
        ::_exit(127);
      std::vector<std::string> args{resy_binary(), "serve", dir.string(), "--port", "0", "--json"};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      for(auto& a : args)
        argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    std::string text;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while(std::chrono::steady_clock::now() < deadline) {
      pollfd p{out[0], POLLIN, 0};
      if(::poll(&p, 1, 200) <= 0)
        continue;
      char buffer[4096];
      const ssize_t n = ::read(out[0], buffer, sizeof buffer);
      if(n <= 0)
        break;
      text.append(buffer, static_cast<std::size_t>(n));
      try {
        started = Json::parse(text);
        break;
      } catch(const std::exception&) {
      }
    }
    ::close(out[0]);
    INFO("stdout: " << text << " stderr: " << slurp(stderr_path));
    REQUIRE(started.is_object());
    port = started["port"].get<int>();
  }

  /// sends SIGINT and waits; the exit status, or -1 if it did not stop within `seconds`
  int interrupt(int seconds = 10)
  {
    ::kill(pid, SIGINT);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    int status = 0;
    while(std::chrono::steady_clock::now() < deadline) {
      if(::waitpid(pid, &status, WNOHANG) == pid) {
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -1;
  }

  ~Server_process()
  {
    if(pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
};

struct Http_reply
{
  int status = 0;
  std::string body;
  Json json;
};

/// sends `raw` bytes to 127.0.0.1:port and reads the reply until the server closes
Http_reply http(int port, const std::string& raw)
{
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
  timeval timeout{60, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  std::size_t sent = 0;
  while(sent < raw.size()) {
    const ssize_t n = ::send(fd, raw.data() + sent, raw.size() - sent, MSG_NOSIGNAL);
    if(n <= 0)
      break; // the server may answer (413, 431) before reading everything
    sent += static_cast<std::size_t>(n);
  }
  std::string reply;
  char buffer[65536];
  for(ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;)
    reply.append(buffer, static_cast<std::size_t>(n));
  ::close(fd);
  Http_reply r;
  if(reply.rfind("HTTP/1.1 ", 0) == 0)
    r.status = std::stoi(reply.substr(9, 3));
  const auto head = reply.find("\r\n\r\n");
  if(head != std::string::npos)
    r.body = reply.substr(head + 4);
  try {
    r.json = Json::parse(r.body);
  } catch(const std::exception&) {
  }
  return r;
}

Http_reply get(int port, const std::string& target)
{
  return http(port, "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n\r\n");
}

Http_reply post(int port, const std::string& target, const std::string& body)
{
  return http(port, "POST " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                        "\r\nX-ReSy-Request: 1\r\nContent-Type: text/plain\r\nContent-Length: " +
                        std::to_string(body.size()) + "\r\n\r\n" + body);
}

std::set<std::string> listing(const fs::path& dir)
{
  std::set<std::string> files;
  for(const auto& entry : fs::recursive_directory_iterator(dir))
    files.insert(entry.path().lexically_relative(dir).generic_string() + (entry.is_directory() ? "/" : ""));
  return files;
}

} // namespace

TEST_CASE("resy serve: files of the folder, 4xx for bad requests, nothing written outside, clean stop on SIGINT",
          "[view][serve][tool]")
{
  // root/ holds the viewer folder, a secret beside it and the server's working folder.
  const fs::path root = temporary_folder("serve");
  const fs::path dir = root / "page", cwd = root / "cwd";
  fs::create_directories(cwd);
  std::ofstream(root / "secret.txt") << "not to be served\n";
  const Run made = resy("view -o " + dir.string() + " --json");
  INFO(made.err);
  REQUIRE(made.exit_code == 0);
  fs::create_directory_symlink(root, dir / "escape"); // a link out of the folder
  const auto before = listing(root);

  Server_process server(dir, cwd, {"--max-body", "4096"});
  CHECK(server.started["url"] == "http://127.0.0.1:" + std::to_string(server.port) + "/");
  const int port = server.port;

  Http_reply r = get(port, "/");
  CHECK(r.status == 200);
  CHECK(r.body.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(get(port, "/lib/three.min.js").status == 200);
  CHECK(get(port, "/view.json").json["format"] == "resy-view");
  // Paths outside the folder.
  for(const char* target :
      {"/../secret.txt", "/%2e%2e/secret.txt", "/data/%2E%2E/%2e%2e/secret.txt", "/escape/secret.txt"})
  {
    r = get(port, target);
    INFO(target << " -> " << r.status << " " << r.body);
    CHECK(r.status == 403);
    CHECK(r.body.find("not to be served") == std::string::npos);
    CHECK(r.json["message"].is_string());
  }
  CHECK(get(port, "/no-such-file.txt").status == 404);
  CHECK(get(port, "/%zz").status == 400);
  CHECK(http(port, "garbage\r\n\r\n").status == 400);
  CHECK(http(port, "PUT /index.html HTTP/1.1\r\nContent-Length: 0\r\n\r\n").status == 405);
  CHECK(http(port, "GET / HTTP/1.1\r\nX-Big: " + std::string(20000, 'a') + "\r\n\r\n").status == 431);
  // Routes.
  r = post(port, "/api/other", "symmetry 4\n");
  CHECK(r.status == 404);
  CHECK(r.json["message"].get<std::string>().find("unknown route") != std::string::npos);
  CHECK(get(port, "/api/field").status == 404);
  CHECK(http(port, "POST /api/field HTTP/1.1\r\nX-ReSy-Request: 1\r\n\r\n").status == 411);
  // Requests that a page of another origin could make: another Host (DNS rebinding), a POST
  // without the viewer's header.
  CHECK(http(port, "GET / HTTP/1.1\r\nHost: evil.example:" + std::to_string(port) + "\r\n\r\n").status == 403);
  CHECK(http(port, "POST /api/field HTTP/1.1\r\nContent-Length: 11\r\n\r\nsymmetry 4\n").status == 403);
  r = post(port, "/api/field", std::string(5000, '#'));
  CHECK(r.status == 413);
  CHECK(r.json["message"].get<std::string>().find("limit") != std::string::npos);
  // Malformed constraint text: 400 naming the line.
  r = post(port, "/api/field", "symmetry 4\nregular face 10 0.2 0.3\n");
  CHECK(r.status == 400);
  CHECK(r.json["error"] == "ERROR_MALFORMED_FILE");
  CHECK(r.json["line"] == 2);
  r = post(port, "/api/field", "singular face 999999 1 1 1 index 1\n");
  CHECK(r.status == 400);
  CHECK(r.json["error"] == "ERROR_INDEX_OUT_OF_RANGE");
  // A good request: the designed field, which satisfies Poincare-Hopf (chi = 0 on the Klein bottle).
  r = post(port, "/api/field",
           "symmetry 4\nsingular face 5000 1 1 1 index 1\nregular face 1000 0.2 0.3 0.5 direction 0 0 1\n");
  INFO(r.body.substr(0, 400));
  REQUIRE(r.status == 200);
  CHECK(r.json["ok"] == true);
  CHECK(r.json["design_elements"] == 2);
  CHECK(r.json["index_sum_numerator"] == 0);
  CHECK(r.json["euler_characteristic"] == 0);
  CHECK(r.json["buffers"]["streamlines"]["count"].get<std::size_t>() > 0);
  long plus = 0;
  for(const auto& s : r.json["singularities"])
    plus += s["index_numerator"].get<int>() > 0;
  CHECK(plus > 0);
  CHECK(fs::is_regular_file(dir / "design" / "field.txt"));
  // resy field reads back what the server kept.
  const Run check = resy("field " + (dir / "mesh.ply").string() + " --method design --constraints " +
                         (dir / "design" / "constraints.txt").string() + " --json");
  CHECK(check.exit_code == 0);

  CHECK(server.interrupt() == 0);
  CHECK(slurp(server.stderr_path).find("stopped") != std::string::npos);
  // Nothing was written outside the folder: the only new files are the two under page/design/.
  auto after = listing(root);
  for(const auto& f : before)
    after.erase(f);
  CHECK(after == std::set<std::string>{"page/design/", "page/design/constraints.txt", "page/design/field.txt"});
  CHECK(fs::is_empty(cwd));
}

TEST_CASE("resy serve: the page shows the field recomputed by the server", "[view][serve][chromium]")
{
  RESY_REQUIRE_CHROMIUM();
  const fs::path dir = temporary_folder("serve-page");
  const Run made = resy("view -o " + dir.string() + " --json");
  REQUIRE(made.exit_code == 0);
  Server_process server(dir, dir, {});
  const Page_result page = page_result("http://127.0.0.1:" + std::to_string(server.port) +
                                           "/index.html?test=recompute&face=1000&bary=0.2,0.3,0.5&face2=5000&k=1",
                                       30000);
  INFO(page.output.dump().substr(0, 600));
  REQUIRE(page.title == "RESY_TEST_DONE");
  CHECK(page.output["status"] == 200);
  CHECK(page.output["response"]["ok"] == true);
  CHECK(page.output["response"]["design_elements"] == 2);
  CHECK(page.output["response"]["index_sum_numerator"] == 0);
  CHECK(server.interrupt() == 0);
}

TEST_CASE("resy serve: refuses a folder that resy view did not write", "[view][serve][tool]")
{
  const fs::path dir = temporary_folder("serve-empty");
  CHECK(resy("serve " + dir.string() + " --port 0").exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_MALFORMED_FILE));
  CHECK(resy("serve " + (dir / "missing").string()).exit_code ==
        ReSy::exit_code(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE));
  CHECK(resy("serve").exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
}
