#include "render/process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "render/render_error.hpp"

namespace fs = std::filesystem;

namespace crater::render {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string find_program(const std::string& name) {
  const auto runnable = [](const std::string& p) { return fs::is_regular_file(p) && ::access(p.c_str(), X_OK) == 0; };
  if (name.find('/') != std::string::npos) return runnable(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && runnable(dir + "/" + name)) return dir + "/" + name;
  return "";
}

CommandOutput run_captured(const std::string& shell_command) {
  CommandOutput r;
  FILE* pipe = ::popen((shell_command + " 2>&1").c_str(), "r");
  if (!pipe) throw RenderError("cannot start a shell for: " + shell_command + " (" + std::strerror(errno) + ")");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.output.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace crater::render
