// The runs' routes (operator/API.md "Runs"): fsae-control's run directories, read only.

#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "operator/operator_server.hpp"
#include "operator/run_scans.hpp"
#include "operator/runs.hpp"

namespace fsae::op {
namespace {

namespace fs = std::filesystem;
constexpr const char* kRun = "/api/runs/([A-Za-z0-9_.-]{1,128})";

// The run directory named by the path, or answers 404 and returns an empty path.
fs::path run_dir(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  const fs::path dir = fs::path(ctx.params.run_dir_root) / id;
  if (!valid_run_id(id) || !fs::is_directory(dir)) {
    send_error(res, 404, "id: no run '" + id + "' under " + ctx.params.run_dir_root);
    return {};
  }
  return dir;
}

// The whole-number query parameter `name` in [lo, hi] into `out` (left as is when absent), or
// answers 400 naming it and returns false.
bool whole_param(const httplib::Request& req, httplib::Response& res, const char* name,
                 unsigned long lo, unsigned long hi, std::size_t& out) {
  if (!req.has_param(name)) return true;
  const std::string v = req.get_param_value(name);
  char* end = nullptr;
  const unsigned long n = std::strtoul(v.c_str(), &end, 10);
  if (v.empty() || v[0] == '-' || *end != '\0' || n < lo || n > hi) {
    send_error(res, 400,
               std::string(name) + ": expected a whole number in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "], got '" + v + "'");
    return false;
  }
  out = n;
  return true;
}

}  // namespace

void install_run_routes(httplib::Server& svr, Context& ctx) {
  svr.Get("/api/runs", [&ctx](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, list_runs_blocking(ctx.params.run_dir_root));
  });
  svr.Get(std::string(kRun) + "/summary",
          [&ctx](const httplib::Request& req, httplib::Response& res) {
            const fs::path dir = run_dir(ctx, req, res);
            if (dir.empty()) return;
            std::ifstream in(dir / "summary.json");
            if (!in) return send_error(res, 404, "summary.json: none (the run was killed?)");
            std::stringstream text;
            text << in.rdbuf();
            res.set_content(text.str(), "application/json");
          });
  svr.Get(std::string(kRun) + "/series",
          [&ctx](const httplib::Request& req, httplib::Response& res) {
            const fs::path dir = run_dir(ctx, req, res);
            if (dir.empty()) return;
            std::size_t every = 1;
            if (!whole_param(req, res, "every", 1, 1'000'000, every)) return;
            try {
              send_json(res, 200, run_series_blocking(dir, every));
            } catch (const std::exception& e) {
              send_error(res, 409, e.what());
            }
          });
  // One cache of scan indexes for the server's lifetime (its handlers hold it).
  auto scans = std::make_shared<RunScans>();
  svr.Get(std::string(kRun) + "/scans",
          [&ctx, scans](const httplib::Request& req, httplib::Response& res) {
            const fs::path dir = run_dir(ctx, req, res);
            if (dir.empty()) return;
            if (!req.has_param("index")) return send_error(res, 400, "index: required");
            std::size_t index = 0;
            if (!whole_param(req, res, "index", 0, 100'000'000, index)) return;
            try {
              send_json(res, 200, scans->scan_blocking(dir, index));
            } catch (const ScanRequestError& e) {
              send_error(res, e.status, e.what());
            }
          });
  svr.Get(std::string(kRun) + "/download",
          [&ctx](const httplib::Request& req, httplib::Response& res) {
            const fs::path dir = run_dir(ctx, req, res);
            if (dir.empty()) return;
            res.set_header("Content-Disposition",
                           "attachment; filename=\"" + dir.filename().string() + ".tar\"");
            res.set_content(tar_directory_blocking(dir), "application/x-tar");
          });
}

}  // namespace fsae::op
