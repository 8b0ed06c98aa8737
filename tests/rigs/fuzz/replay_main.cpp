// shoal-fuzz-replay: the fuzz targets without libFuzzer (built with any
// compiler), so a CI without clang still exercises them. It runs every file
// given (directories: each file in them) and then --random N generated
// inputs: random bytes for byte targets, random mutations of the given files
// for text targets. A property violation aborts; the input that did it is
// saved first (--crash-file) so it can be replayed. An input running longer
// than --input-timeout is saved and fails the run too (libFuzzer's -timeout):
// a hang is a finding, not a stalled CI job.

#include <fcntl.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "shoal/cli/usage.hpp"
#include "targets.hpp"

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

// The input being run, for the abort handler (set before each run).
const Bytes* g_current = nullptr;
std::string g_crash_file;

extern "C" void save_input_and_die(int sig) {
  if (g_current && !g_crash_file.empty()) {
    const int fd = ::open(g_crash_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      const auto n = ::write(fd, g_current->data(), g_current->size());
      (void)n;
      ::close(fd);
    }
    static const char msg[] = "fuzz-replay: input saved to the --crash-file\n";
    const auto m = ::write(2, msg, sizeof msg - 1);
    (void)m;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void input_timed_out(int) {
  static const char msg[] = "fuzz-replay: an input ran longer than --input-timeout (a hang or runaway work)\n";
  const auto m = ::write(2, msg, sizeof msg - 1);
  (void)m;
  std::abort();  // save_input_and_die saves it
}

/// Arms (seconds > 0) or disarms (0) the one-shot per-input alarm.
void arm_input_timer(double seconds) {
  itimerval t{};
  t.it_value.tv_sec = static_cast<time_t>(seconds);
  t.it_value.tv_usec = static_cast<suseconds_t>((seconds - static_cast<double>(t.it_value.tv_sec)) * 1e6);
  ::setitimer(ITIMER_REAL, &t, nullptr);
}

Bytes read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<fs::path> expand(const std::vector<std::string>& paths) {
  std::vector<fs::path> files;
  for (const auto& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<fs::path> in_dir;
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        if (e.is_regular_file()) in_dir.push_back(e.path());
      }
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.emplace_back(p);
    }
  }
  return files;
}

/// Small edits that keep most of a YAML file and break one thing.
Bytes mutate(const Bytes& seed, std::mt19937_64& rng, std::size_t max_len) {
  static const std::vector<std::string> tokens{
      "nan", ".nan", ".inf", "-.inf", "-1", "0", "1e309", "1e9", "-0", "[", "]", "{", "}", ": ", ", ", "\n", "\n  - ",
      "- ", "#", "'", "\"", "&a ", "*a", "!!str ", "~", "null", "true", "id: ", "position: [", "radius: ",
      "robots:", "threats:", "obstacles:", "arena:", "box: {min: [0, 0], max: [", "random: {count: ", "binn:",
      "  A: ", "local_size: ", "99999999999999999999", "\t", "<<: "};
  Bytes out = seed;
  const int edits = std::uniform_int_distribution<int>(1, 8)(rng);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = out.empty() ? 0 : std::uniform_int_distribution<std::size_t>(0, out.size())(rng);
    switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
      case 0:
        if (!out.empty() && at < out.size()) out[at] = static_cast<std::uint8_t>(rng());
        break;
      case 1: {
        const auto& t = tokens[std::uniform_int_distribution<std::size_t>(0, tokens.size() - 1)(rng)];
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), t.begin(), t.end());
        break;
      }
      case 2: {
        const std::size_t len = std::uniform_int_distribution<std::size_t>(1, 16)(rng);
        const std::size_t end = std::min(out.size(), at + len);
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(at), out.begin() + static_cast<std::ptrdiff_t>(end));
        break;
      }
      case 3: {
        const std::size_t len = std::uniform_int_distribution<std::size_t>(1, 32)(rng);
        const std::size_t end = std::min(out.size(), at + len);
        const Bytes piece(out.begin() + static_cast<std::ptrdiff_t>(at), out.begin() + static_cast<std::ptrdiff_t>(end));
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), piece.begin(), piece.end());
        break;
      }
      default: {
        const auto digit = static_cast<std::uint8_t>('0' + rng() % 10);
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), digit);
        break;
      }
    }
  }
  if (out.size() > max_len) out.resize(max_len);
  return out;
}

Bytes random_bytes(std::mt19937_64& rng, std::size_t max_len) {
  Bytes out(std::uniform_int_distribution<std::size_t>(0, max_len)(rng));
  for (auto& b : out) b = static_cast<std::uint8_t>(rng());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shoal-fuzz-replay: runs the shoal fuzz targets on files and generated inputs (no libFuzzer needed)"};
  std::string target_name;
  std::vector<std::string> paths;
  long long random_inputs = 0;
  std::uint64_t seed = 1;
  std::size_t max_len = 4096;
  double max_seconds = 0.0;
  double input_timeout = 10.0;
  app.add_option("--target", target_name, "controller, scenario or params")
      ->required()
      ->check(CLI::IsMember({"controller", "scenario", "params"}));
  app.add_option("--random", random_inputs, "generated inputs to run after the files")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the generated inputs")->capture_default_str();
  app.add_option("--max-len", max_len, "longest generated input [bytes]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-seconds", max_seconds, "stop generating after this long (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--input-timeout", input_timeout, "an input running longer fails the run, saved (0: no limit) [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--crash-file", g_crash_file, "where the input of a violation is saved")->capture_default_str();
  app.add_option("paths", paths, "corpus files or directories");
  g_crash_file = "fuzz-replay-crash.bin";
  if (const auto code = shoal::cli::parse(app, argc, argv)) return *code;
  const shoal::fuzz::NamedTarget* target = shoal::fuzz::find_target(target_name);
  const std::vector<fs::path> files = expand(paths);
  for (const auto& f : files) {
    if (!fs::is_regular_file(f)) {
      std::fprintf(stderr, "fuzz-replay: %s is not a file or directory\n", f.c_str());
      return 2;
    }
  }
  std::signal(SIGABRT, save_input_and_die);
  std::signal(SIGSEGV, save_input_and_die);
  std::signal(SIGALRM, input_timed_out);
  const auto run = [&](const Bytes& in) {
    g_current = &in;
    arm_input_timer(input_timeout);
    target->run(in.data(), in.size());
    arm_input_timer(0.0);
  };

  const auto begin = std::chrono::steady_clock::now();
  std::vector<Bytes> seeds;
  for (const auto& f : files) {
    seeds.push_back(read_file(f));
    run(seeds.back());
  }
  std::mt19937_64 rng(seed);
  long long generated = 0;
  Bytes input;
  for (; generated < random_inputs; ++generated) {
    if (max_seconds > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() >= max_seconds) {
      break;
    }
    if (target->text && !seeds.empty()) {
      input = mutate(seeds[std::uniform_int_distribution<std::size_t>(0, seeds.size() - 1)(rng)], rng, max_len);
    } else {
      input = random_bytes(rng, max_len);
    }
    run(input);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::printf("fuzz-replay %s: %zu files + %lld generated inputs in %.1f s (%.0f inputs/s), no property violated\n",
              target->name.data(), files.size(), generated, seconds,
              seconds > 0 ? static_cast<double>(files.size() + static_cast<std::size_t>(generated)) / seconds : 0.0);
  return 0;
}
