#include "ndrl/core/files.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "ndrl/core/error.hpp"
#include "ndrl/core/run_dir.hpp"

namespace ndrl {
namespace fs = std::filesystem;

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ndrl-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

using AtomicWrite = TempDir;
using RunDirTest = TempDir;

// The pid of a process that has ended (a child, reaped).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  EXPECT_GT(child, 0);
  EXPECT_EQ(::waitpid(child, nullptr, 0), child);
  return child;
}

TEST_F(AtomicWrite, ReplacesContentAndLeavesNoTemporaries) {
  const fs::path file = dir_ / "sub" / "metrics.csv";
  write_file_atomic(file, "a,b\n1,2\n");
  write_file_atomic(file, "a,b\n3,4\n");
  EXPECT_EQ(read_file(file), "a,b\n3,4\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(file.parent_path())) ++entries;
  EXPECT_EQ(entries, 1);
}

// The streamed write: pieces smaller than its 1 MiB buffer, single characters, and one larger
// than the buffer, in order, make the file byte for byte; a writer that throws (as a failing
// serializer would) leaves the old content and no temporary.
TEST_F(AtomicWrite, StreamedWriteKeepsEveryByteInOrderAndAThrowLeavesTheOldFile) {
  const fs::path file = dir_ / "state.pt";
  std::string expected;
  for (int i = 0; i < 3000; ++i) expected += "row " + std::to_string(i) + ",";
  std::string big(std::size_t{3} << 20, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>('a' + (i * 7919) % 26);
  expected += big;
  expected += "xyz";
  write_file_atomic(file, [&](std::ostream& out) {
    for (int i = 0; i < 3000; ++i) out << "row " << i << ",";
    out.write(big.data(), static_cast<std::streamsize>(big.size()));
    for (char c : std::string("xyz")) out.put(c);
  });
  EXPECT_EQ(read_file(file), expected);

  EXPECT_THROW(write_file_atomic(file,
                                 [&](std::ostream& out) {
                                   out.write(big.data(), static_cast<std::streamsize>(big.size()));
                                   throw BadInput("serializer failed");
                                 }),
               BadInput);
  EXPECT_EQ(read_file(file), expected);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1);
}

// A process killed inside a write leaves its "<file>.tmp-<pid>" behind. They go, at any depth,
// when their writer is dead, or is this process (which writes one file at a time, so none of
// its own is being written when a directory is reopened); those of other live processes, which
// may be writing, stay, and so does every other file.
TEST_F(AtomicWrite, StaleTemporariesOfDeadWritersAreRemoved) {
  const std::string dead = std::to_string(dead_pid()), self = std::to_string(::getpid());
  const std::string live = std::to_string(::getppid());
  const std::vector<std::string> stale{"metrics.csv.tmp-" + dead, "checkpoints/models.pt.tmp-" + dead,
                                       "checkpoints/cells/L1-ode.csv.tmp-" + dead, "config.yaml.tmp-" + self};
  const std::vector<std::string> kept{"metrics.csv",    "checkpoints/models.pt", "eval.csv.tmp-" + live,
                                      "notes.tmp-abc",  "notes.tmp-",            ".tmp-" + dead,
                                      "a.tmp-" + dead + "x"};
  for (const auto* names : {&stale, &kept})
    for (const auto& name : *names) {
      fs::create_directories((dir_ / name).parent_path());
      std::ofstream(dir_ / name) << "x";
    }
  EXPECT_EQ(remove_stale_temporaries(dir_), stale.size());
  for (const auto& name : stale) EXPECT_FALSE(fs::exists(dir_ / name)) << name;
  for (const auto& name : kept) EXPECT_TRUE(fs::exists(dir_ / name)) << name;
  EXPECT_EQ(remove_stale_temporaries(dir_ / "missing"), 0u);
}

TEST_F(RunDirTest, ReopeningRemovesStaleTemporaries) {
  RunDir::open(dir_ / "run", "seed: 1\n");
  const fs::path left = dir_ / "run" / "checkpoints" / ("models.pt.tmp-" + std::to_string(dead_pid()));
  std::ofstream(left) << "x";
  EXPECT_TRUE(RunDir::open(dir_ / "run", "seed: 1\n").resumed());
  EXPECT_FALSE(fs::exists(left));
}

TEST_F(AtomicWrite, UnreadableFileIsBadInput) { EXPECT_THROW(read_file(dir_ / "missing"), BadInput); }

TEST_F(RunDirTest, SameConfigResumesAndOtherConfigIsRefused) {
  const RunDir first = RunDir::open(dir_ / "run", "seed: 1\n");
  EXPECT_FALSE(first.resumed());
  EXPECT_TRUE(fs::is_directory(first.checkpoints()));
  EXPECT_EQ(read_file(first.file("config.yaml")), "seed: 1\n");
  const RunDir again = RunDir::open(dir_ / "run", "seed: 1\n");
  EXPECT_TRUE(again.resumed());
  try {
    RunDir::open(dir_ / "run", "seed: 2\n");
    FAIL() << "a different config must be refused";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("'seed: 1' there, 'seed: 2' here"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(first.file("config.yaml")), "seed: 1\n");  // nothing overwritten
}

// A directory from an older build lacks a key added since: it resumes when that key holds its
// default here, and is refused when the new run sets it otherwise.
TEST_F(RunDirTest, OlderConfigResumesWhenNewKeysHoldTheirDefaults) {
  RunDir::open(dir_ / "run", "seed: 1\n");
  // This build's resolution: the existing text plus the new key's default.
  const RunDir::Reresolve reresolve = [](const std::string& existing) { return existing + "select: last\n"; };
  EXPECT_TRUE(RunDir::open(dir_ / "run", "seed: 1\nselect: last\n", reresolve).resumed());
  EXPECT_EQ(read_file(dir_ / "run" / "config.yaml"), "seed: 1\n");  // left as it was
  EXPECT_THROW(RunDir::open(dir_ / "run", "seed: 1\nselect: best\n", reresolve), BadInput);
  EXPECT_THROW(RunDir::open(dir_ / "run", "seed: 1\nselect: last\n"), BadInput);  // no reresolve: strict
  // An existing config this build cannot read is another run, not an error of its own.
  const RunDir::Reresolve unreadable = [](const std::string&) -> std::string { throw BadInput("field 'x' unknown"); };
  try {
    RunDir::open(dir_ / "run", "seed: 1\nselect: last\n", unreadable);
    FAIL() << "an unreadable existing config must be refused";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("holds another config"), std::string::npos) << e.what();
  }
}

TEST(CpuDescription, NamesTheFirstProcessorsModelFamilyAndModel) {
  const std::string two_processors =
      "processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 26\nmodel\t\t: 2\nmodel name\t: AMD EPYC\n"
      "flags\t\t: fpu avx512f\n\nprocessor\t: 1\ncpu family\t: 25\nmodel\t\t: 17\nmodel name\t: Other\n\n";
  EXPECT_EQ(cpu_description(two_processors), "AMD EPYC (family 26 model 2)");
  EXPECT_EQ(cpu_description("\nprocessor : 0\nmodel name : Some CPU\n"), "Some CPU");
  // An arm64 /proc/cpuinfo names neither.
  EXPECT_EQ(cpu_description("processor\t: 0\nBogoMIPS\t: 50.00\nCPU part\t: 0xd0c\n"), "unknown");
  EXPECT_EQ(cpu_description(""), "unknown");
}

// Every start appends one row naming the build, the machine and whether it went on from an
// earlier start's checkpoints; a file of the builds before the cpu or the resumed column keeps
// its rows, with an empty cell for each column they lack.
TEST_F(RunDirTest, ProvenanceGetsARowPerStartWithTheCpuAndWhetherItResumed) {
  const fs::path file = dir_ / "run" / "provenance.csv";
  const auto last_cell = [](const std::string& text, int from_end) {
    std::string row = text.substr(0, text.size() - 1);
    row = row.substr(row.rfind('\n') + 1);
    for (int i = 0; i < from_end; ++i) row = row.substr(0, row.rfind(','));
    return row.substr(row.rfind(',') + 1);
  };
  RunDir::open(dir_ / "run", "seed: 1\n");
  const std::string first = read_file(file);
  const std::string header = std::string(kProvenanceHeader) + "\n";
  ASSERT_EQ(first.rfind(header, 0), 0u) << first;
  ASSERT_EQ(header, "started_utc,commit,gemm_backend,cpu_kernels,threads,host,pid,cpu,resumed\n");
  const std::string row = first.substr(header.size());
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 8) << row;
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 2) << first;
  const std::string cpu = last_cell(first, 1);
  EXPECT_NE(cpu, "");
  EXPECT_NE(cpu, "unknown") << "this Linux machine's /proc/cpuinfo names its CPU";
  EXPECT_EQ(last_cell(first, 0), "no") << "a new directory has nothing to go on from";

  // Reopened without checkpoints (the machine that held them is gone): it begins anew.
  RunDir::open(dir_ / "run", "seed: 1\n");
  EXPECT_EQ(last_cell(read_file(file), 0), "no");
  // With a checkpoint of the earlier start it goes on from there.
  write_file_atomic(dir_ / "run" / "checkpoints" / "manifest.yaml", "epochs_done: 3\n");
  RunDir::open(dir_ / "run", "seed: 1\n");
  const std::string third = read_file(file);
  EXPECT_EQ(std::count(third.begin(), third.end(), '\n'), 4) << third;
  EXPECT_EQ(last_cell(third, 0), "yes");

  const std::string old_rows = "2026-12-18T18:09:43Z,c3e8b2a7fd9a,oneDNN 2.6.3 (AVX-512 kernels),AVX512,1,vm,13598\n"
                               "2026-12-18T18:23:20Z,080dad431076,oneDNN 2.6.3 (AVX-512 kernels),AVX512,1,vm,19522\n";
  write_file_atomic(file, "started_utc,commit,gemm_backend,cpu_kernels,threads,host,pid\n" + old_rows);
  RunDir::open(dir_ / "run", "seed: 1\n");
  const std::string upgraded = read_file(file);
  const std::string want_start = header +
                                 "2026-12-18T18:09:43Z,c3e8b2a7fd9a,oneDNN 2.6.3 (AVX-512 kernels),AVX512,1,vm,13598,,\n"
                                 "2026-12-18T18:23:20Z,080dad431076,oneDNN 2.6.3 (AVX-512 kernels),AVX512,1,vm,19522,,\n";
  ASSERT_EQ(upgraded.rfind(want_start, 0), 0u) << upgraded;
  EXPECT_EQ(last_cell(upgraded, 1), cpu);
  EXPECT_EQ(last_cell(upgraded, 0), "yes");

  const std::string cpu_rows = "2026-12-22T08:53:58Z,ea270800b17e,oneDNN 2.6.3 (AVX-512 kernels),AVX512,2,vm,12553,AMD EPYC\n";
  write_file_atomic(file, "started_utc,commit,gemm_backend,cpu_kernels,threads,host,pid,cpu\n" + cpu_rows);
  RunDir::open(dir_ / "run", "seed: 1\n");
  const std::string upgraded_cpu = read_file(file);
  ASSERT_EQ(upgraded_cpu.rfind(header + "2026-12-22T08:53:58Z,ea270800b17e,oneDNN 2.6.3 (AVX-512 kernels),AVX512,2,vm,12553,AMD EPYC,\n", 0),
            0u)
      << upgraded_cpu;
  EXPECT_EQ(std::count(upgraded_cpu.begin(), upgraded_cpu.end(), '\n'), 3) << upgraded_cpu;
}

TEST(DataPath, FindsShippedAssetsFromTheExecutable) {
  EXPECT_TRUE(fs::is_directory(data_path("assets/mjcf")));
  EXPECT_THROW(data_path("assets/does-not-exist"), Error);
}

}  // namespace ndrl
