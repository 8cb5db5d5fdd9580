// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#include "common/checkpoint.h"
#include "common/error.h"
#include "common/log.h"

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>
#include <vector>

namespace lcefsi::checkpoint
{
namespace
{
namespace fs = std::filesystem;

constexpr char magic[8] = {'L', 'C', 'E', 'F', 'S', 'I', 'C', 'K'};
constexpr std::uint32_t format_version = 1;

/// FNV-1a, 64 bits: a torn or altered file is told from a whole one
std::uint64_t checksum(const std::string& b)
{
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : b)
  {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string step_name(long step)
{
  return fmt::format("step_{:08d}", step);
}

/// The complete checkpoints of a run folder, oldest first
std::vector<std::pair<long, fs::path>> complete(const fs::path& run_dir)
{
  std::vector<std::pair<long, fs::path>> out;
  std::error_code ec;
  const fs::path root = run_dir / "checkpoints";
  if (!fs::is_directory(root, ec))
    return out;
  for (const auto& e : fs::directory_iterator(root, ec))
  {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.rfind("step_", 0) != 0 || name.size() != 13
        || !fs::exists(e.path() / "checkpoint.txt", ec))
      continue;
    try
    {
      out.emplace_back(std::stol(name.substr(5)), e.path());
    }
    catch (const std::exception&)
    {
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::map<std::string, std::string> read_info(const fs::path& file)
{
  std::ifstream in(file);
  LCEFSI_CHECK(in.good(), "checkpoint {} cannot be read", file.string());
  std::map<std::string, std::string> m;
  std::string line;
  while (std::getline(in, line))
  {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos)
      m[line.substr(0, eq)] = line.substr(eq + 3);
  }
  for (const char* k : {"kind", "step", "time_s", "ranks"})
    LCEFSI_CHECK(m.count(k), "checkpoint {} has no '{}' line: it is damaged",
                 file.string(), k);
  return m;
}
} // namespace

void write(const Control& c, const std::string& kind, long step, double time,
           const archive::Writer& state, MPI_Comm comm)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const fs::path root = c.dir / "checkpoints";
  const fs::path tmp = root / ("." + step_name(step) + ".tmp");
  const fs::path final = root / step_name(step);
  std::string failure;
  std::error_code ec;
  if (rank == 0)
  {
    fs::create_directories(root, ec);
    fs::remove_all(tmp, ec);
    fs::create_directories(tmp, ec);
    if (ec)
      failure = fmt::format("cannot create checkpoint folder {}: {}",
                            tmp.string(), ec.message());
  }
  int ok = failure.empty();
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  LCEFSI_CHECK(ok, "{}",
               failure.empty() ? "checkpoint: rank 0 could not create its "
                                 "folder"
                               : failure);
  {
    const fs::path file = tmp / fmt::format("rank_{}.bin", rank);
    std::ofstream out(file, std::ios::binary);
    const std::string& b = state.bytes();
    const std::uint64_t n = b.size(), h = checksum(b);
    out.write(magic, sizeof magic);
    out.write(reinterpret_cast<const char*>(&format_version),
              sizeof format_version);
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.close();
    ok = out.good();
    if (!ok)
      failure = fmt::format("cannot write checkpoint file {}", file.string());
  }
  int all = 0;
  MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, comm);
  LCEFSI_CHECK(all, "checkpoint of step {}: {}", step,
               failure.empty() ? "another rank could not write its file"
                               : failure);
  if (rank == 0)
  {
    {
      std::ofstream info(tmp / "checkpoint.txt");
      info << fmt::format("# lcefsi checkpoint: the state after time step {}; "
                          "lcefsi resume <run folder> continues from it\n"
                          "kind = {}\nstep = {}\ntime_s = {:.17g}\nranks = "
                          "{}\nformat = {}\n",
                          step, kind, step, time, size, format_version);
      ok = info.good();
      std::ofstream scene(tmp / "scene.bin", std::ios::binary);
      scene.write(c.scene.data(), static_cast<std::streamsize>(c.scene.size()));
      scene.close();
      ok = ok && scene.good();
      std::ofstream toml(tmp / "scene.toml");
      toml << c.scene_toml;
      toml.close();
      ok = ok && toml.good();
    }
    fs::remove_all(final, ec);
    fs::rename(tmp, final, ec);
    if (!ok || ec)
      failure = fmt::format("cannot complete checkpoint {}: {}", final.string(),
                            ec ? ec.message() : "checkpoint.txt not written");
    else
    {
      // the oldest beyond keep go
      auto have = complete(c.dir);
      for (std::size_t i = 0;
           i + static_cast<std::size_t>(std::max(c.keep, 1)) < have.size(); ++i)
        fs::remove_all(have[i].second, ec);
      log::info("checkpoint of step {} (t = {:.6g} s) written: {}", step, time,
                final.string());
    }
  }
  ok = failure.empty();
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  LCEFSI_CHECK(ok, "{}",
               failure.empty() ? "checkpoint: rank 0 could not complete it"
                               : failure);
}

Info newest(const fs::path& run_dir)
{
  const auto have = complete(run_dir);
  LCEFSI_CHECK(!have.empty(),
               "'{}' holds no checkpoint (no complete checkpoints/step_<n>/ "
               "folder); allowed: the output folder of a run with "
               "output.checkpoint_interval > 0, or one stopped by SIGINT or "
               "SIGTERM",
               run_dir.string());
  Info i;
  i.path = have.back().second;
  const auto m = read_info(i.path / "checkpoint.txt");
  i.kind = m.at("kind");
  try
  {
    i.step = std::stol(m.at("step"));
    i.time = std::stod(m.at("time_s"));
    i.ranks = std::stoi(m.at("ranks"));
  }
  catch (const std::exception&)
  {
    throw Error(fmt::format("checkpoint {}: its step, time_s or ranks is not "
                            "a number: it is damaged",
                            (i.path / "checkpoint.txt").string()));
  }
  return i;
}

archive::Reader read(const fs::path& checkpoint, const std::string& kind,
                     MPI_Comm comm)
{
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const auto m = read_info(checkpoint / "checkpoint.txt");
  LCEFSI_CHECK(m.at("kind") == kind,
               "checkpoint {} is of a {} run, not of a {} run like this scene",
               checkpoint.string(), m.at("kind"), kind);
  LCEFSI_CHECK(m.at("ranks") == std::to_string(size),
               "checkpoint {} was written on {} MPI ranks; resume it on as "
               "many (mpirun -np {}), not on {}",
               checkpoint.string(), m.at("ranks"), m.at("ranks"), size);
  const fs::path file = checkpoint / fmt::format("rank_{}.bin", rank);
  std::ifstream in(file, std::ios::binary);
  LCEFSI_CHECK(in.good(), "checkpoint file {} cannot be read", file.string());
  char head[sizeof magic];
  std::uint32_t version = 0;
  std::uint64_t n = 0;
  in.read(head, sizeof head);
  in.read(reinterpret_cast<char*>(&version), sizeof version);
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  LCEFSI_CHECK(in.good() && std::equal(head, head + sizeof head, magic),
               "{} is not an lcefsi checkpoint file", file.string());
  LCEFSI_CHECK(version == format_version,
               "checkpoint file {} has format {}; this lcefsi reads format {}",
               file.string(), version, format_version);
  std::string b;
  std::uint64_t h = 0;
  in.seekg(0, std::ios::end);
  const auto end = static_cast<std::uint64_t>(in.tellg());
  const std::uint64_t head_size = sizeof magic + sizeof version + sizeof n;
  LCEFSI_CHECK(end == head_size + n + sizeof h,
               "checkpoint file {} is {} bytes, not the {} its header says: "
               "it is truncated",
               file.string(), end, head_size + n + sizeof h);
  in.seekg(static_cast<std::streamoff>(head_size));
  b.resize(n);
  in.read(b.data(), static_cast<std::streamsize>(n));
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  LCEFSI_CHECK(in.good() && h == checksum(b),
               "checkpoint file {} fails its checksum: it is damaged",
               file.string());
  return archive::Reader(std::move(b), file.string());
}

void maybe_kill(const Control& c, long step)
{
  if (c.kill_after_step > 0 && step == c.kill_after_step)
  {
    log::warn("test hook: killing the process after step {}", step);
    std::raise(SIGKILL);
  }
}

} // namespace lcefsi::checkpoint
