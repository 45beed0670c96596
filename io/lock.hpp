// An exclusive lock on a folder: `flock` on FOLDER/.lock, which holds the holder's pid. A second evonav
// on the same folder is refused at once, naming the folder and the holder. The kernel drops the lock when its
// holder dies, so a lock file left by a killed process is simply taken over (with a note).
#pragma once

#include <string>

namespace evonav::io {

class FolderLock {
 public:
  // Creates the folder if missing (io::make_folder) and locks it. Throws InputError "FOLDER: in use by another
  // evonav process (pid N) ..." when another process holds it, or naming the OS reason when the lock file cannot be
  // made.
  explicit FolderLock(const std::string& folder);
  // Releases the lock and removes the lock file, and the folder too if this lock created it and it stayed empty.
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // "took over FOLDER/.lock left by pid N, which has ended" when the previous holder died without releasing it;
  // empty otherwise.
  const std::string& note() const { return note_; }

 private:
  std::string folder_, path_, note_;
  int fd_ = -1;
  bool created_ = false;
};

}  // namespace evonav::io
