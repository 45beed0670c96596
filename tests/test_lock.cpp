// Folder locks: a second holder is refused naming the first one's pid, a lock left by a dead process is taken
// over with a note, and releasing leaves the folder as it was.
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/lock.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

using namespace evonav;
using evonav::testing::input_error;
namespace fs = std::filesystem;

namespace {

std::string fresh(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_lock_" + name + std::to_string(::getpid());
  fs::remove_all(d);
  return d;
}

// The pid of a process that has ended.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

}  // namespace

TEST(Lock, ASecondHolderIsRefusedNamingTheFirst) {
  const auto d = fresh("second");
  {
    const io::FolderLock first(d);
    EXPECT_TRUE(first.note().empty());
    EXPECT_TRUE(fs::exists(d + "/.lock"));
    try {
      const io::FolderLock second(d);  // another open file description: flock refuses it as it would another process
      FAIL() << "the second lock was granted";
    } catch (const io::InputError& e) {
      EXPECT_EQ(std::string(e.what()), d + ": in use by another evonav process (pid " + std::to_string(::getpid()) +
                                           "); wait for it to end or stop it, then run the command again");
    }
  }
  EXPECT_FALSE(fs::exists(d));  // made by the lock, and left empty: removed with it
  fs::create_directories(d);
  std::ofstream(d + "/kept") << "x";
  { const io::FolderLock again(d); }
  EXPECT_TRUE(fs::exists(d + "/kept"));
  EXPECT_FALSE(fs::exists(d + "/.lock"));
}

TEST(Lock, ALockLeftByADeadProcessIsTakenOverWithANote) {
  const auto d = fresh("stale");
  fs::create_directories(d);
  const pid_t gone = dead_pid();
  std::ofstream(d + "/.lock") << gone << "\n";
  const io::FolderLock lock(d);
  EXPECT_EQ(lock.note(), "took over " + d + "/.lock left by pid " + std::to_string(gone) + ", which has ended");
  std::ifstream in(d + "/.lock");
  pid_t now = 0;
  in >> now;
  EXPECT_EQ(now, ::getpid());
}

TEST(Lock, FolderProblemsNameTheReason) {
  const auto d = fresh("dangling");
  fs::create_directories(d);
  fs::create_symlink(d + "/missing-target", d + "/out");
  try {
    const io::FolderLock lock(d + "/out");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), d + "/out: is a symbolic link to a missing target (" + d + "/missing-target)");
  }
  std::ofstream(d + "/file") << "x";
  try {
    const io::FolderLock lock(d + "/file");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), d + "/file: exists and is not a folder");
  }
  try {
    const io::FolderLock lock(d + "/file/sub");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), d + "/file/sub: cannot create the folder (Not a directory)");
  }
}

TEST(Lock, ALockFileThatIsALinkIsRefusedAndItsTargetLeftAlone) {
  const auto d = fresh("link");
  fs::create_directories(d);
  const auto outside = d + "_outside.txt";
  { std::ofstream(outside) << "precious\n"; }
  fs::create_symlink(outside, d + "/.lock");
  EXPECT_EQ(input_error([&] { io::FolderLock lock(d); }),
            d + "/.lock: is a symbolic link; evonav's lock files are regular files it makes itself: remove it");
  std::ifstream in(outside);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "precious\n");
  // A dangling link creates nothing where it points.
  fs::remove(d + "/.lock");
  fs::create_symlink(d + "_missing/none", d + "/.lock");
  EXPECT_NE(input_error([&] { io::FolderLock lock(d); }).find("is a symbolic link"), std::string::npos);
  EXPECT_FALSE(fs::exists(d + "_missing"));
  fs::remove_all(d);
  fs::remove(outside);
}

TEST(Lock, TheHoldersPidIsReadAsAPidOnly) {
  const auto d = fresh("garbage");
  fs::create_directories(d);
  // A large lock file with escape sequences, held by another process: the message shows no byte of it.
  { std::ofstream(d + "/.lock") << std::string(1 << 20, '\x1b'); }
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open((d + "/.lock").c_str(), O_RDWR);
    ::flock(fd, LOCK_EX);
    (void)!::write(ready[1], "x", 1);
    ::sleep(5);
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_EQ(
      input_error([&] { io::FolderLock lock(d); }),
      d + ": in use by another evonav process (its lock file holds no pid yet); wait for it to end or stop it, then "
          "run the command again");
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  // A live process's pid in a lock it does not hold is not called ended.
  { std::ofstream(d + "/.lock", std::ios::trunc) << ::getppid() << "\n"; }
  {
    const io::FolderLock lock(d);
    EXPECT_EQ(lock.note(), fmt::format("took over {}/.lock left by pid {}, which is running but does not hold the lock "
                                       "(the file was left behind or copied)",
                                       d, ::getppid()));
  }
  fs::remove_all(d);
}
