#include "ConvertCommand.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/InstalledData.h"
#include "hv/core/Json.h"
#include "hv/core/ModelBundle.h"

#include <dirent.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <vector>

extern char** environ;

namespace {

// Runs `argv` (argv[0] looked up on PATH), its stderr on ours unless `quiet`, and returns its exit status;
// 127 when it cannot be started. No shell: file names with spaces or quotes reach the script as they are.
int runProgram(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // Its stdout (the script's own summary, naming the staging folder) is not ours: ours is for --json.
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (quiet) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool emptyFolder(const std::string& path) {
  DIR* dir = opendir(path.c_str());
  if (!dir) return false;
  bool empty = true;
  while (const dirent* entry = readdir(dir)) {
    if (std::strcmp(entry->d_name, ".") != 0 && std::strcmp(entry->d_name, "..") != 0) empty = false;
  }
  closedir(dir);
  return empty;
}

// A python3 that can import torch: the converter's only need. The first on PATH is often a virtual
// environment without it, so Debian's is tried too.
std::string pythonWithTorch(const std::string& chosen) {
  std::vector<std::string> candidates;
  if (!chosen.empty()) {
    candidates = {chosen};
  } else if (const char* env = std::getenv("HANDVIEW_PYTHON"); env && *env) {
    candidates = {env};
  } else {
    candidates = {"python3", "/usr/bin/python3"};
  }
  for (const std::string& python : candidates) {
    if (runProgram({python, "-c", "import torch"}, /*quiet=*/true) == 0) return python;
  }
  std::string tried;
  for (const std::string& python : candidates) tried += (tried.empty() ? "" : ", ") + python;
  throw hv::Error("no python3 with torch found (tried " + tried +
                  "): install python3-torch, or name one with --python or $HANDVIEW_PYTHON");
}

}  // namespace

ConvertCommand::ConvertCommand(CLI::App& app) {
  command_ = app.add_subcommand("convert", "Turn the official checkpoints (.pth) into a model bundle");
  command_->footer(
      "Examples:\n"
      "  handview convert --teacher 25select3.pth --student 25select3_light.pth --dataset nyu --out "
      "models/official-nyu\n"
      "  handview convert --teacher icvl_25select3.pth --dataset icvl --out models/official-icvl --half\n"
      "Runs tools/convert_official_checkpoint.py with a python3 that has torch (checkpoints are read without\n"
      "running any code in them), then loads the bundle back strictly; an existing bundle is replaced only with\n"
      "--force, and only once the new one has loaded.");
  command_->add_option("--teacher", teacher_, "Teacher checkpoint of train_a2j.py (A2J + confidence net)")->required();
  command_->add_option("--student", student_, "Student checkpoint of view_select_a2j.py (ConfNet)");
  command_->add_option("--dataset", dataset_, "nyu or icvl (joints, camera, cube)")
      ->required()
      ->check(CLI::IsMember({"nyu", "icvl"}));
  command_->add_option("--out", out_, "Bundle folder to write")->required();
  command_->add_option("--name", name_, "Bundle name (default: from the file names)");
  command_->add_flag("--half", half_, "Store the weights as F16 (half the size)");
  command_->add_flag("--force", force_, "Replace a bundle already in --out");
  command_->add_option("--python", python_,
                       "python3 with torch (default: $HANDVIEW_PYTHON, python3, /usr/bin/python3)");
  command_->add_flag("--json", json_, "Print one JSON document");
}

int ConvertCommand::run() const {
  std::string target = out_;  // "dir/" would put the staging folder inside the one it replaces
  while (target.size() > 1 && target.back() == '/') target.pop_back();
  for (const std::string& file : {teacher_, student_}) {
    if (!file.empty() && !hv::FileSystem::isFile(file)) throw hv::Error(file + ": no such checkpoint file");
  }
  if (hv::FileSystem::exists(target)) {
    if (!hv::FileSystem::isDirectory(target)) throw hv::Error(target + ": exists and is not a folder");
    const bool bundle = hv::FileSystem::exists(hv::FileSystem::join(target, "model.json"));
    if (bundle && !force_) throw hv::Error(target + ": already holds a model bundle (pass --force to replace it)");
    // Replacing means deleting: never a folder that holds anything but a bundle.
    if (!bundle && !emptyFolder(target))
      throw hv::Error(target + ": not empty and not a model bundle; choose another --out");
  }
  const std::string script = hv::InstalledData::converterScript();
  if (!hv::FileSystem::isFile(script))
    throw hv::Error(script + ": the converter script is missing from this installation");
  const std::string python = pythonWithTorch(python_);

  // Written beside the target and moved there only once it loads: a failed conversion leaves --out as it was.
  const std::string staging = target + ".converting-" + std::to_string(getpid());
  hv::FileSystem::removeAll(staging);
  std::vector<std::string> argv = {python, script, "--teacher", teacher_, "--dataset", dataset_, "--out", staging};
  if (!student_.empty()) argv.insert(argv.end(), {"--student", student_});
  if (!name_.empty()) argv.insert(argv.end(), {"--name", name_});
  if (half_) argv.push_back("--half");
  const int code = runProgram(argv, /*quiet=*/false);
  std::shared_ptr<hv::ModelBundle> loaded;
  try {
    if (code != 0)
      throw hv::Error(teacher_ + ": the converter failed (exit " + std::to_string(code) + "; its message is above)");
    loaded = hv::ModelBundle::load(staging);
  } catch (...) {
    hv::FileSystem::removeAll(staging);
    throw;
  }
  if (hv::FileSystem::exists(target)) hv::FileSystem::removeAll(target);
  hv::FileSystem::rename(staging, target);

  const hv::ModelBundleInfo& info = loaded->info();
  if (json_) {
    hv::Json out;
    out["out"] = target;
    out["name"] = info.name;
    out["joint_layout"] = info.jointLayout;
    out["joints"] = loaded->jointCount();
    out["backbone"] = info.backbone;
    out["student"] = info.hasStudent;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << target << ": bundle " << info.name << ", " << info.jointLayout << " (" << loaded->jointCount()
              << " joints), " << info.backbone
              << (info.hasStudent ? ", with student" : ", no student (LIGHT unavailable)") << "\n";
  }
  return 0;
}
