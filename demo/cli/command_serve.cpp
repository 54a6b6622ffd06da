// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy serve DIR [--port P] [--max-body BYTES] [--json]: a small HTTP/1.1 server on 127.0.0.1 for a
// folder written by `resy view`: the folder's files (GET, HEAD) and one route, POST /api/field, that
// computes the designed field of the posted constraint text on the folder's mesh (doc/viewer.md).
#include "cli_support.h"
#include "view_support.h"

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/field_io.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace resy_cli {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t stop_requested = 0;
void on_stop_signal(int) { stop_requested = 1; }

constexpr std::size_t max_head_bytes = 16384;
constexpr int socket_timeout_seconds = 10;

struct Request
{
  std::string method, target, path, query, body;
  std::map<std::string, std::string> headers; // lower-case names
};

struct Response
{
  int status = 200;
  std::string type = "application/json";
  std::string body;
  bool head_only = false;
};

const char* reason(int status)
{
  switch(status) {
  case 200: return "OK";
  case 400: return "Bad Request";
  case 403: return "Forbidden";
  case 404: return "Not Found";
  case 405: return "Method Not Allowed";
  case 408: return "Request Timeout";
  case 409: return "Conflict";
  case 411: return "Length Required";
  case 413: return "Payload Too Large";
  case 422: return "Unprocessable Entity";
  case 431: return "Request Header Fields Too Large";
  case 501: return "Not Implemented";
  default: return "Internal Server Error";
  }
}

Response error_response(int status, const std::string& message, const std::string& error = std::string(),
                        std::size_t line = 0)
{
  Json j;
  j["ok"] = false;
  j["status"] = status;
  if(!error.empty())
    j["error"] = error;
  j["message"] = message;
  if(line > 0)
    j["line"] = line;
  Response r;
  r.status = status;
  r.body = j.dump() + "\n";
  return r;
}

/// The state of one server: the folder, its mesh with frames, and the field options of the page.
struct Server
{
  fs::path root; // canonical
  std::shared_ptr<const ReSy::Field_surface> surface;
  std::string surface_problem; // why there is no field surface
  int default_n = 4;
  Viewer_field_options field_options;
  std::size_t max_body = 1 << 20;
  std::size_t requests = 0;
  int port = 0;
};

bool send_all(int fd, const char* data, std::size_t size)
{
  while(size > 0) {
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if(n < 0 && errno == EINTR && !stop_requested)
      continue;
    if(n <= 0)
      return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void send_response(int fd, const Response& r)
{
  std::ostringstream head;
  head << "HTTP/1.1 " << r.status << " " << reason(r.status) << "\r\nContent-Type: " << r.type
       << "\r\nContent-Length: " << r.body.size()
       << "\r\nConnection: close\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n\r\n";
  const std::string h = head.str();
  if(send_all(fd, h.data(), h.size()) && !r.head_only)
    send_all(fd, r.body.data(), r.body.size());
}

/// reads the request head and body; on failure fills `error` with the response to send
bool read_request(int fd, const Server& server, Request& request, Response& error)
{
  std::string data;
  char buffer[8192];
  std::size_t head_end = std::string::npos;
  while(head_end == std::string::npos) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if(n < 0 && errno == EINTR && !stop_requested)
      continue;
    if(n <= 0) {
      error = error_response(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) ? 408 : 400, "incomplete request head");
      return false;
    }
    data.append(buffer, static_cast<std::size_t>(n));
    head_end = data.find("\r\n\r\n");
    if((head_end == std::string::npos ? data.size() : head_end) > max_head_bytes) {
      error = error_response(431, "the request head is larger than " + std::to_string(max_head_bytes) + " bytes");
      return false;
    }
  }
  std::istringstream head(data.substr(0, head_end));
  std::string line, version;
  std::getline(head, line);
  if(!line.empty() && line.back() == '\r')
    line.pop_back();
  std::istringstream first(line);
  if(!(first >> request.method >> request.target >> version) || version.rfind("HTTP/1.", 0) != 0 ||
     request.target.empty() || request.target[0] != '/')
  {
    error = error_response(400, "malformed request line");
    return false;
  }
  while(std::getline(head, line)) {
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    const auto colon = line.find(':');
    if(colon == std::string::npos || colon == 0) {
      error = error_response(400, "malformed header line");
      return false;
    }
    std::string name = line.substr(0, colon), value = line.substr(colon + 1);
    for(auto& c : name)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t") + 1);
    if(request.headers.count(name) && name == "content-length" && request.headers[name] != value) {
      error = error_response(400, "conflicting Content-Length headers");
      return false;
    }
    request.headers[name] = value;
  }
  const auto q = request.target.find('?');
  request.path = request.target.substr(0, q);
  request.query = q == std::string::npos ? std::string() : request.target.substr(q + 1);
  if(request.headers.count("transfer-encoding")) {
    error = error_response(501, "Transfer-Encoding is not supported; send a Content-Length");
    return false;
  }
  std::size_t length = 0;
  if(request.headers.count("content-length")) {
    const std::string& v = request.headers["content-length"];
    if(v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos) {
      error = error_response(400, "malformed Content-Length");
      return false;
    }
    length = std::stoull(v);
  } else if(request.method == "POST") {
    error = error_response(411, "POST needs a Content-Length");
    return false;
  }
  if(length > server.max_body) {
    error = error_response(413, "the body has " + std::to_string(length) + " bytes; the limit is " +
                                    std::to_string(server.max_body));
    return false;
  }
  request.body = data.substr(head_end + 4);
  while(request.body.size() < length) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if(n < 0 && errno == EINTR && !stop_requested)
      continue;
    if(n <= 0) {
      error = error_response(400, "the body is shorter than its Content-Length");
      return false;
    }
    request.body.append(buffer, static_cast<std::size_t>(n));
  }
  if(request.body.size() > length) {
    error = error_response(400, "more bytes than the Content-Length (pipelining is not supported)");
    return false;
  }
  return true;
}

/// decodes %XX escapes; false for a malformed escape or a NUL byte
bool percent_decode(const std::string& in, std::string& out)
{
  out.clear();
  for(std::size_t i = 0; i < in.size(); ++i) {
    if(in[i] != '%') {
      out += in[i];
      continue;
    }
    if(i + 2 >= in.size() || !std::isxdigit(static_cast<unsigned char>(in[i + 1])) ||
       !std::isxdigit(static_cast<unsigned char>(in[i + 2])))
      return false;
    out += static_cast<char>(std::stoi(in.substr(i + 1, 2), nullptr, 16));
    i += 2;
  }
  return out.find('\0') == std::string::npos;
}

std::string content_type(const fs::path& p)
{
  static const std::map<std::string, std::string> types = {{".html", "text/html; charset=utf-8"},
                                                           {".js", "text/javascript; charset=utf-8"},
                                                           {".css", "text/css; charset=utf-8"},
                                                           {".json", "application/json"},
                                                           {".txt", "text/plain; charset=utf-8"},
                                                           {".png", "image/png"},
                                                           {".svg", "image/svg+xml"},
                                                           {".obj", "text/plain; charset=utf-8"}};
  const auto it = types.find(p.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

Response serve_file(const Server& server, const Request& request)
{
  std::string path;
  if(!percent_decode(request.path, path))
    return error_response(400, "malformed percent escape in the path");
  if(path.find('\\') != std::string::npos)
    return error_response(400, "backslashes are not allowed in paths");
  std::istringstream segments(path);
  for(std::string segment; std::getline(segments, segment, '/');)
    if(segment == "..")
      return error_response(403, "'..' is not allowed in paths");
  if(path.back() == '/')
    path += "index.html";
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(server.root / fs::path(path).relative_path(), ec);
  const fs::path relative = file.lexically_relative(server.root);
  if(ec || relative.empty() || *relative.begin() == "..")
    return error_response(403, "the path is outside the served folder");
  if(!fs::is_regular_file(file, ec))
    return error_response(404, "no such file: " + path);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  if(!in)
    return error_response(404, "cannot read " + path);
  Response r;
  r.type = content_type(file);
  r.body = content.str();
  r.head_only = request.method == "HEAD";
  return r;
}

Response compute_field(const Server& server, const Request& request)
{
  if(!server.surface)
    return error_response(409, "this folder's mesh carries no field: " + server.surface_problem);
  const auto start = std::chrono::steady_clock::now();
  std::istringstream in(request.body);
  std::vector<ReSy::Design_element> elements;
  int symmetry = 0;
  ReSy::Error_detail text;
  if(const auto e = ReSy::read_design_elements(in, *server.surface, elements, symmetry, text);
     e != ReSy::Error_code::OK)
    return error_response(400,
                          (text.line > 0 ? "line " + std::to_string(text.line) + ": " : std::string()) + text.message,
                          ReSy::get_error_name(e), text.line);
  ReSy::Field_options options;
  options.n = symmetry > 0 ? symmetry : server.default_n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::compute_designed_field(server.surface, elements, options, field, report, &detail);
     e != ReSy::Error_code::OK)
    return error_response(422, detail.message.empty() ? ReSy::get_error_message(e) : detail.message,
                          ReSy::get_error_name(e));
  Json j;
  if(const auto e = viewer_field_layers(field, server.field_options, j); e != ReSy::Error_code::OK)
    return error_response(500, "cannot trace the streamlines", ReSy::get_error_name(e));
  // Keep what was computed, inside the folder only: design/constraints.txt and design/field.txt.
  std::error_code ec;
  fs::create_directories(server.root / "design", ec);
  ReSy::Singularity_report singularities;
  std::ostringstream field_text;
  const bool written = ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK &&
                       ReSy::write_reflection_field(field_text, field, &singularities) == ReSy::Error_code::OK;
  const bool saved =
      !ec && written &&
      write_file_atomically((server.root / "design" / "constraints.txt").string(), request.body) ==
          ReSy::Error_code::OK &&
      write_file_atomically((server.root / "design" / "field.txt").string(), field_text.str()) == ReSy::Error_code::OK;
  j["ok"] = true;
  j["design_elements"] = elements.size();
  j["constrained_vertices"] = report.constrained_vertices;
  j["energy"] = report.energy;
  j["saved"] = saved ? Json({"design/constraints.txt", "design/field.txt"}) : Json::array();
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Response r;
  r.body = j.dump() + "\n";
  return r;
}

Response route(const Server& server, const Request& request)
{
  // Only pages of this server talk to it: a Host other than the loopback address (DNS rebinding)
  // is refused, and a POST must carry a header that cross-origin pages cannot send unasked.
  const auto host = request.headers.find("host");
  const std::string port = ":" + std::to_string(server.port);
  if(host != request.headers.end() && host->second != "127.0.0.1" + port && host->second != "localhost" + port)
    return error_response(403,
                          "unexpected Host '" + host->second.substr(0, 100) + "'; use http://127.0.0.1" + port + "/");
  if(request.method == "POST" && request.headers.count("x-resy-request") == 0)
    return error_response(403, "POST needs the header X-ReSy-Request (sent by the viewer page)");
  if(request.method == "POST")
    return request.path == "/api/field"
               ? compute_field(server, request)
               : error_response(404, "unknown route: POST " + request.path + " (the one POST route is /api/field)");
  if(request.method != "GET" && request.method != "HEAD")
    return error_response(405, "method " + request.method + " is not allowed (GET, HEAD, POST /api/field)");
  if(request.path.rfind("/api/", 0) == 0)
    return error_response(404, "unknown route: " + request.method + " " + request.path);
  return serve_file(server, request);
}

void handle_connection(int fd, Server& server)
{
  timeval timeout{socket_timeout_seconds, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  Request request;
  Response response;
  if(read_request(fd, server, request, response))
    response = route(server, request);
  ++server.requests;
  std::string target = request.target.substr(0, 200);
  for(auto& c : target) // the log shows what was asked, not control characters
    if(!std::isprint(static_cast<unsigned char>(c)))
      c = '?';
  std::cerr << "resy serve: " << (request.method.empty() ? "-" : request.method.substr(0, 16)) << " "
            << (target.empty() ? "-" : target) << " -> " << response.status << "\n";
  send_response(fd, response);
  // Let the client read the reply before the socket closes: closing with unread input (a refused
  // body) would reset the connection. Drain for at most a second and a bounded number of bytes.
  ::shutdown(fd, SHUT_WR);
  timeval drain{1, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &drain, sizeof drain);
  char buffer[16384];
  std::size_t drained = 0;
  for(ssize_t n; drained < (std::size_t(16) << 20) && (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;)
    drained += static_cast<std::size_t>(n);
}

/// loads the folder's manifest and mesh; false (with the exit code) when the folder is no viewer folder
bool open_folder(const std::string& dir, Server& server, int& code)
{
  std::error_code ec;
  server.root = fs::canonical(dir, ec);
  if(ec || !fs::is_directory(server.root)) {
    code = fail(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE, dir, "not a folder");
    return false;
  }
  std::ifstream manifest_file(server.root / "view.json");
  Json manifest;
  try {
    manifest = Json::parse(manifest_file);
  } catch(const std::exception&) {
    code = fail(ReSy::Error_code::ERROR_MALFORMED_FILE, (server.root / "view.json").string(),
                "missing or malformed; write the folder with 'resy view -o DIR'");
    return false;
  }
  if(manifest.value("format", "") != "resy-view") {
    code =
        fail(ReSy::Error_code::ERROR_MALFORMED_FILE, (server.root / "view.json").string(), "not a resy view manifest");
    return false;
  }
  if(manifest.contains("n") && manifest["n"].is_number_integer() && manifest["n"].get<int>() > 0)
    server.default_n = manifest["n"].get<int>();
  if(manifest.contains("field_options") && manifest["field_options"].is_object()) {
    const Json& o = manifest["field_options"];
    server.field_options.streamlines = o.value("streamlines", server.field_options.streamlines);
    server.field_options.streamline_length = o.value("streamline_length", server.field_options.streamline_length);
    server.field_options.max_glyph_vertices = o.value("max_glyph_vertices", server.field_options.max_glyph_vertices);
    server.field_options.glyph_length = o.value("glyph_length", server.field_options.glyph_length);
  }
  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface((server.root / "mesh.ply").string(), surface, code))
    return false;
  ReSy::Error_detail detail;
  if(ReSy::make_field_surface(surface, server.surface, &detail) != ReSy::Error_code::OK) {
    server.surface_problem = detail.message;
    std::cerr << "resy serve: note: POST /api/field is refused: " << detail.message << "\n";
  }
  return true;
}

int open_listener(int port, int& bound_port)
{
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if(fd < 0)
    return -1;
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK); // 127.0.0.1 only
  socklen_t size = sizeof address;
  if(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(fd, 16) != 0 ||
     ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0)
  {
    ::close(fd);
    return -1;
  }
  bound_port = ntohs(address.sin_port);
  return fd;
}

int run_serve(const std::vector<std::string>& args)
{
  po::options_description options("resy serve DIR [options]: serve a folder written by 'resy view' on 127.0.0.1");
  options.add_options()("help,h", "show this help")("dir", po::value<std::string>(), "the folder")(
      "port", po::value<int>()->default_value(8018), "TCP port on 127.0.0.1 (0: any free port, printed)")(
      "max-body", po::value<std::size_t>()->default_value(1 << 20), "largest accepted request body in bytes")(
      "json", "print one JSON object (url, port, folder) on stdout when listening");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "serve", code))
    return code;
  if(!vm.count("dir"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "serve", "needs the folder written by 'resy view -o DIR'");
  const int port = vm["port"].as<int>();
  if(port < 0 || port > 65535)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--port", "must be in 0..65535");
  Server server;
  server.max_body = vm["max-body"].as<std::size_t>();
  if(!open_folder(vm["dir"].as<std::string>(), server, code))
    return code;
  int bound = 0;
  const int listener = open_listener(port, bound);
  if(listener < 0)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--port",
                "cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno));

  struct sigaction action
  {
  }, old_int{}, old_term{}, old_pipe{};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0; // no SA_RESTART: a blocked accept or recv returns EINTR
  stop_requested = 0;
  ::sigaction(SIGINT, &action, &old_int);
  ::sigaction(SIGTERM, &action, &old_term);
  struct sigaction ignore
  {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old_pipe);

  server.port = bound;
  const std::string url = "http://127.0.0.1:" + std::to_string(bound) + "/";
  if(vm.count("json")) {
    Json j;
    j["url"] = url;
    j["port"] = bound;
    j["folder"] = server.root.string();
    j["max_body"] = server.max_body;
    j["field_route"] = server.surface ? Json("/api/field") : Json(nullptr);
    print_json(j);
  } else {
    std::cout << "serving " << server.root.string() << " at " << url << " (Ctrl-C stops)\n";
  }
  std::cout.flush();
  while(!stop_requested) {
    pollfd p{listener, POLLIN, 0};
    const int ready = ::poll(&p, 1, 500);
    if(ready <= 0)
      continue;
    const int client = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
    if(client < 0)
      continue;
    handle_connection(client, server);
    ::close(client);
  }
  ::close(listener);
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  ::sigaction(SIGPIPE, &old_pipe, nullptr);
  std::cerr << "resy serve: stopped after " << server.requests << " requests\n";
  return 0;
}

const Registration registration({"serve",
                                 "serve a 'resy view' folder on 127.0.0.1 and recompute designed fields for it",
                                 run_serve});

} // namespace
} // namespace resy_cli
