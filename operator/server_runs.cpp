// The runs' routes (operator/API.md "Runs"): fsae-control's run directories, read only.

#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "operator/operator_server.hpp"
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
            if (req.has_param("every")) {
              const std::string v = req.get_param_value("every");
              char* end = nullptr;
              const unsigned long n = std::strtoul(v.c_str(), &end, 10);
              if (v.empty() || *end != '\0' || n < 1 || n > 1'000'000) {
                return send_error(res, 400, "every: expected a whole number in [1, 1000000]");
              }
              every = n;
            }
            try {
              send_json(res, 200, run_series_blocking(dir, every));
            } catch (const std::exception& e) {
              send_error(res, 409, e.what());
            }
          });
  svr.Get(std::string(kRun) + "/scans", [](const httplib::Request&, httplib::Response& res) {
    send_error(res, 501, "scans: not served yet (the lidar captures are not decoded here)");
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
