#include "bubbledem/study/slurm_script.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <filesystem>

#include "bubbledem/base/files.hpp"
#include "bubbledem/error.hpp"

namespace bubbledem::study {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string header(const Study& s, const SlurmSettings& o, const std::string& what) {
  std::string h = "#!/bin/bash\n";
  h += fmt::format("#SBATCH --job-name=bubbledem-{}-{}\n", s.name, what);
  if (!o.partition.empty()) h += "#SBATCH --partition=" + o.partition + "\n";
  return h;
}

std::string array_script(const Study& s, const SlurmSettings& o, const std::string& dir) {
  std::string t = header(s, o, "shards");
  t += fmt::format("#SBATCH --array=0-{}{}\n", o.shards - 1,
                   o.max_running > 0 ? fmt::format("%{}", o.max_running) : "");
  t += fmt::format("#SBATCH --ntasks=1\n#SBATCH --cpus-per-task={}\n", o.cpus_per_task);
  if (!o.mem_per_cpu.empty()) t += "#SBATCH --mem-per-cpu=" + o.mem_per_cpu + "\n";
  t += "#SBATCH --time=" + o.time + "\n";
  t += "#SBATCH --requeue\n";  // killed (preempted, node lost): run again, resumes from the journal
  t += "#SBATCH --chdir=" + fs::current_path().string() + "\n";  // the study file as given
  t += fmt::format("#SBATCH --output={}/logs/shard-%a.out\n", dir);
  t += "# Shard I of N: the cases whose id hashes to I; rerun resumes from its journal.\n";
  t += "set -euo pipefail\n";
  t += fmt::format("exec {} study {} --shard \"${{SLURM_ARRAY_TASK_ID}}/{}\" \\\n"
                   "  --out {}/shards/\"${{SLURM_ARRAY_TASK_ID}}\" --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\"\n",
                   quoted(o.binary), quoted(s.file), o.shards, quoted(dir));
  return t;
}

std::string merge_script(const Study& s, const SlurmSettings& o, const std::string& dir,
                         const std::string& out) {
  std::string t = header(s, o, "merge");
  t += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  if (!o.mem_per_cpu.empty()) t += "#SBATCH --mem-per-cpu=" + o.mem_per_cpu + "\n";
  t += "#SBATCH --time=00:30:00\n";
  t += fmt::format("#SBATCH --output={}/logs/merge.out\n", dir);
  t += "#SBATCH --chdir=" + fs::current_path().string() + "\n";
  t += "# After every shard succeeded (submit.sh: --dependency=afterok); refuses, writing\n"
       "# nothing, if a case is missing or doubled.\nset -euo pipefail\n";
  t += fmt::format("exec {} study merge {}/shards/{{0..{}}} --out {}\n", quoted(o.binary),
                   quoted(dir), o.shards - 1, quoted(out));
  return t;
}

std::string submit_script(const std::string& dir) {
  return fmt::format(
      "#!/bin/bash\n# Submits the shards as an array job and the merge after it.\nset -euo pipefail\n"
      "cd {0}\nmkdir -p logs shards\n"
      "array=$(sbatch --parsable array.sbatch)\narray=${{array%%;*}}\n"
      "merge=$(sbatch --parsable --dependency=afterok:$array merge.sbatch)\nmerge=${{merge%%;*}}\n"
      "echo \"array job $array, merge job $merge\"\n",
      quoted(dir));
}

void write_executable(const std::string& path, const std::string& text) {
  io::write_file_atomic(path, text);
  ::chmod(path.c_str(), 0755);
}

}  // namespace

void write_slurm_scripts(const Study& s, const SlurmSettings& o) {
  if (o.shards < 1) throw InputError("--shards " + std::to_string(o.shards) + ": needs at least 1");
  if (o.max_running < 0 || o.cpus_per_task < 1)
    throw InputError("--max-running needs >= 0 and --cpus-per-task >= 1");
  const std::string dir = fs::absolute(o.dir).lexically_normal().string();
  const std::string out =
      o.out.empty() ? dir + "/study" : fs::absolute(o.out).lexically_normal().string();
  io::ensure_directory(dir);
  io::ensure_directory(dir + "/logs");
  io::ensure_directory(dir + "/shards");
  write_executable(dir + "/array.sbatch", array_script(s, o, dir));
  write_executable(dir + "/merge.sbatch", merge_script(s, o, dir, out));
  write_executable(dir + "/submit.sh", submit_script(dir));
}

}  // namespace bubbledem::study
