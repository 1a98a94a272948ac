// fsae-operator: the non-RT process for maps and the operator link, serving the web console.
//   fsae-operator [--config F] [--set operator.KEY=V]...   serve (operator/API.md)
//   fsae-operator passwd FILE                             set the password from standard input
// Prints "fsae-operator: serving http://ADDRESS:PORT" once it listens.

#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <thread>

#include "config/cli.hpp"
#include "control/control_params.hpp"
#include "deploy/notify/notifier.hpp"
#include "operator/operator_params.hpp"
#include "operator/operator_server.hpp"
#include "operator/password.hpp"

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "passwd") {
    if (argc != 3) {
      std::cerr << "usage: fsae-operator passwd FILE   (the password on standard input)\n";
      return 2;
    }
    return fsae::op::run_passwd_blocking(argv[2], std::cin, std::cerr);
  }
  CLI::App app{"fsae-operator: maps, the operator link and the web console"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  CLI11_PARSE(app, argc, argv);

  fsae::config::Loader loader;
  fsae::op::OperatorParams params{};
  loader.bind(fsae::op::operator_section(), params);
  // [control.*] too: the preview must use the speed profile's settings the car runs with.
  fsae::control::ControlParams control{};
  fsae::control::bind_control_params(loader, control);
  // [control.racing]: a saved map's racing line as fsae-map places it.
  fsae::control::racing::RacingConfig racing{};
  loader.bind(fsae::control::racing::racing_section(), racing);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
    fsae::control::ControlConfig checked{};
    if (const auto s = fsae::control::make_control_config(control, checked); !s.ok()) {
      throw std::runtime_error(s.error);
    }
    const fsae::op::ListenAddress at = fsae::op::parse_listen(params.listen);
    const std::string hash = fsae::op::read_password_file_blocking(params.password_file);
    // The signals go to one thread that stops the server, not to whichever thread they hit.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    ::signal(SIGPIPE, SIG_IGN);
    fsae::op::OperatorServer server(params, control, racing, hash);
    std::thread stopper([&] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      server.stop();
    });
    std::printf("fsae-operator: serving http://%s:%d\n", at.host.c_str(), server.port());
    std::fflush(stdout);
    // systemd (Type=notify): ready once it listens. No WatchdogSec= for it: it is not in the
    // liveness chain (the car drives and stops without it).
    const fsae::deploy::Notifier notifier = fsae::deploy::Notifier::from_environment();
    (void)notifier.send_blocking(fsae::deploy::ready_message("serving"));
    server.serve_blocking();
    (void)notifier.send_blocking(fsae::deploy::stopping_message());
    // Stopped otherwise than by a signal (the listener failed): wake the stopper to end.
    ::kill(::getpid(), SIGTERM);
    stopper.join();
    return 0;
  } catch (const fsae::config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fsae-operator: " << e.what() << "\n";
    return 2;
  }
}
