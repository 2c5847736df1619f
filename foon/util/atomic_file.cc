#include "foon/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <random>
#include <set>

#include "foon/util/diagnostics.h"

namespace foon {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int error_number) {
  throw WriteError("cannot write " + path + ": " + what + ": " + std::strerror(error_number));
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw WriteError("cannot write " + path + ": " + why);
}

/// The temporary files being written, for the signal handler: a tool stopped by Ctrl-C
/// or `kill` while writing removes them, as it does on any other failure. (SIGKILL cannot
/// be caught: then a temporary file stays, and the output is still untouched.) The slots
/// come in blocks, chained as more are needed, so that every temporary file of a run is
/// known however many there are; the handler only reads them (lock-free atomics and
/// unlink are async-signal-safe).
constexpr std::size_t slots_per_block = 64;
struct PendingBlock {
  char path[slots_per_block][PATH_MAX];
  std::atomic<int> in_use[slots_per_block];
  std::atomic<PendingBlock*> next;
};
PendingBlock first_block = {};
std::mutex registering;

extern "C" void remove_temporary_and_stop(int signal_number) {
  for (PendingBlock* block = &first_block; block; block = block->next.load(std::memory_order_acquire)) {
    for (std::size_t i = 0; i < slots_per_block; ++i) {
      if (block->in_use[i].load(std::memory_order_acquire)) ::unlink(block->path[i]);
    }
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

/// Registers a temporary file for the handler; its slot's flag, or null when the path is
/// too long to hold (the file is then only removed on failures the tool sees).
std::atomic<int>* register_temporary(const std::string& temporary) {
  if (temporary.size() >= PATH_MAX) return nullptr;
  const std::lock_guard<std::mutex> lock(registering);
  for (PendingBlock* block = &first_block;; block = block->next.load(std::memory_order_acquire)) {
    for (std::size_t i = 0; i < slots_per_block; ++i) {
      if (block->in_use[i].load(std::memory_order_relaxed)) continue;
      std::memcpy(block->path[i], temporary.c_str(), temporary.size() + 1);
      block->in_use[i].store(1, std::memory_order_release);
      return &block->in_use[i];
    }
    if (!block->next.load(std::memory_order_acquire)) {
      // Blocks are never freed: the handler may be walking them at any moment.
      block->next.store(new PendingBlock{}, std::memory_order_release);  // NOLINT(cppcoreguidelines-owning-memory)
    }
  }
}

void unregister_temporary(std::atomic<int>*& slot) {
  if (slot) slot->store(0, std::memory_order_release);
  slot = nullptr;
}

/// The descriptor an output path names when it, or a link on the way to it, is one of the
/// process's own (/dev/stdout, /dev/fd/N, /proc/self/fd/N): written into, as the shell set
/// it up (appending to a log, say), never replaced; -1 otherwise.
int own_descriptor(const std::string& path) {
  const std::vector<std::string> prefixes = {"/proc/self/fd/", "/dev/fd/",
                                             "/proc/" + std::to_string(::getpid()) + "/fd/"};
  std::string current = path;
  for (int links = 0; links < 40; ++links) {
    for (const std::string& prefix : prefixes) {
      if (current.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string number = current.substr(prefix.size());
      if (number.empty() || number.size() > 9 || number.find_first_not_of("0123456789") != std::string::npos) break;
      return std::stoi(number);
    }
    std::string target(PATH_MAX, '\0');
    const ssize_t length = ::readlink(current.c_str(), target.data(), target.size());
    if (length < 0) return -1;  // not a link: the end of the chain
    target.resize(static_cast<std::size_t>(length));
    const auto slash = current.rfind('/');
    if (!target.empty() && target.front() != '/' && slash != std::string::npos) target.insert(0, current, 0, slash + 1);
    current = target;
  }
  return -1;
}

/// What a temporary file's name beside `target` starts with: the target's own name and
/// ".tmp.", that name cut short (at a character's start) where the six letters after it
/// would pass the longest name its folder holds, so that an output whose name is valid is
/// never refused for its temporary file's.
std::string temporary_prefix(const std::string& target) {
  constexpr std::size_t added = 5 + 6;  // ".tmp." and six letters
  const auto slash = target.rfind('/');
  const std::size_t name_start = slash == std::string::npos ? 0 : slash + 1;
  const std::string folder = slash == std::string::npos ? "." : target.substr(0, slash + 1);
  const long longest = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  const std::size_t room = (longest > 0 ? static_cast<std::size_t>(longest) : std::size_t{NAME_MAX}) - added;
  std::string prefix = target;
  if (prefix.size() - name_start > room) {
    std::size_t cut = name_start + room;
    while (cut > name_start && (static_cast<unsigned char>(prefix[cut]) & 0xC0) == 0x80) --cut;
    prefix.resize(cut);
  }
  return prefix + ".tmp.";
}

/// A temporary file beside `target`, made as a new file is (0666 less the umask), so that
/// a new output gets the permissions any new file would. Its name in `name`.
int create_temporary(const std::string& target, std::string& name) {
  static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device random;
  const std::string prefix = temporary_prefix(target);
  for (int attempt = 0; attempt < 100; ++attempt) {
    name = prefix;
    for (int i = 0; i < 6; ++i) name += letters[random() % (sizeof letters - 1)];
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

/// The file an output replaces: the path with its symbolic links followed, so that the
/// link stays and the file it names is replaced (a dangling link names the file to make).
std::string replaced_file(const std::string& path) {
  std::string current = path;
  for (int links = 0; links < 40; ++links) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) {
      // A link that names a file by something other than its path (/proc/self/fd/N of a
      // deleted file, say) cannot be replaced by renaming onto what it says.
      struct stat through_links {
      }, found{};
      if (current != path && ::stat(path.c_str(), &through_links) == 0 &&
          (::stat(current.c_str(), &found) != 0 || found.st_dev != through_links.st_dev ||
           found.st_ino != through_links.st_ino)) {
        refuse(path, "it links to a file that cannot be replaced by its name; write to the file itself");
      }
      return current;
    }
    std::string target(PATH_MAX, '\0');
    const ssize_t length = ::readlink(current.c_str(), target.data(), target.size());
    if (length < 0) fail(path, "read the link", errno);
    target.resize(static_cast<std::size_t>(length));
    const auto slash = current.rfind('/');
    if (!target.empty() && target.front() != '/' && slash != std::string::npos) {
      target.insert(0, current, 0, slash + 1);  // relative to the link's folder
    }
    current = target;
  }
  fail(path, "follow its links", ELOOP);
}

/// Syncs the file systems the temporary files are on, each once.
void sync_file_systems(const std::vector<std::unique_ptr<AtomicFile>>& files) {
  std::set<dev_t> synced;
  for (const auto& file : files) {
    const std::string& temporary = file->temporary();
    const auto slash = temporary.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : temporary.substr(0, slash + 1);
    const int fd = ::open(folder.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat info {};
    if (fd < 0 || ::fstat(fd, &info) != 0) {
      if (fd >= 0) ::close(fd);
      ::sync();
      return;
    }
    if (synced.insert(info.st_dev).second && ::syncfs(fd) != 0) ::sync();
    ::close(fd);
  }
}

}  // namespace

void remove_temporaries_on_signals() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
      // A signal the tool was started to ignore (nohup, a background job) stays ignored.
      struct sigaction before {};
      if (::sigaction(signal_number, nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
      std::signal(signal_number, remove_temporary_and_stop);
    }
  });
}

bool written_in_place(const std::string& path) {
  if (path == "-" || own_descriptor(path) >= 0) return true;
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode) && !S_ISBLK(info.st_mode);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    to_stdout_ = in_place_ = true;
    return;
  }
  if (const int own = own_descriptor(path_); own >= 0) {
    in_place_ = true;
    fd_ = ::fcntl(own, F_DUPFD_CLOEXEC, 0);
    if (fd_ < 0) fail(path_, "write to descriptor " + std::to_string(own), errno);
    return;
  }
  struct stat info {};
  if (::stat(path_.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    if (S_ISDIR(info.st_mode)) refuse(path_, "it is a folder");
    if (S_ISBLK(info.st_mode)) refuse(path_, "it is a block device (a disk); an output is never written onto one");
    // A device, a FIFO (whose reader it waits for), a terminal: written into, as cp does.
    in_place_ = true;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) fail(path_, "open", errno);
    return;
  }
  target_ = replaced_file(path_);
  struct stat replaced {};
  if (::stat(target_.c_str(), &replaced) == 0) mode_ = static_cast<int>(replaced.st_mode & 07777);
  fd_ = create_temporary(target_, temporary_);
  if (fd_ < 0) fail(path_, "cannot create a temporary file beside it", errno);
  pending_ = register_temporary(temporary_);
}

AtomicFile::~AtomicFile() {
  if (!done_) abandon();
}

void AtomicFile::abandon() {
  done_ = true;
  if (to_stdout_) return;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (in_place_) return;
  ::unlink(temporary_.c_str());
  unregister_temporary(pending_);
}

void AtomicFile::write(std::string_view bytes) {
  if (to_stdout_) {
    std::cout << bytes;
    if (!std::cout) throw WriteError("cannot write to standard output");
    return;
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      abandon();
      fail(path_, "write", saved);
    }
    written += static_cast<std::size_t>(n);
  }
}

void AtomicFile::close(bool sync) {
  if (to_stdout_) {
    std::cout.flush();
    if (!std::cout) throw WriteError("cannot write to standard output");
    return;
  }
  // A file written in place keeps its mode and is not synced (a FIFO or a device cannot be);
  // a file replaced keeps the permissions it had.
  if (!in_place_ && ((sync && ::fsync(fd_) != 0) || (mode_ >= 0 && ::fchmod(fd_, static_cast<mode_t>(mode_)) != 0))) {
    const int saved = errno;
    abandon();
    fail(path_, "flush", saved);
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int saved = errno;
    abandon();
    fail(path_, "close", saved);
  }
}

void AtomicFile::rename() {
  done_ = true;
  if (in_place_) return;
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temporary_.c_str());
    unregister_temporary(pending_);
    fail(path_, "rename", saved);
  }
  unregister_temporary(pending_);
}

void AtomicFile::commit(bool sync) {
  close(sync);
  rename();
}

void OutputSet::add(std::string path, Writer writer) {
  outputs_.emplace_back(std::move(path), std::move(writer));
}

void OutputSet::add(std::string path, std::string content) {
  add(std::move(path), [content = std::move(content)](const Sink& sink) { sink(content); });
}

void OutputSet::commit() {
  std::vector<std::unique_ptr<AtomicFile>> replaced;
  std::vector<const std::pair<std::string, Writer>*> in_place;
  for (const auto& output : outputs_) {
    if (written_in_place(output.first)) {
      in_place.push_back(&output);
      continue;
    }
    replaced.push_back(std::make_unique<AtomicFile>(output.first));
    AtomicFile& file = *replaced.back();
    output.second([&file](std::string_view piece) { file.write(piece); });
    file.close(false);
  }
  sync_file_systems(replaced);
  for (const auto* output : in_place) {
    AtomicFile file(output->first);
    output->second([&file](std::string_view piece) { file.write(piece); });
    file.commit(false);
  }
  for (auto& file : replaced) file->rename();
  outputs_.clear();
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  file.write(content);
  file.commit();
}

bool write_new_file(const std::string& path, const std::string& content) {
  std::string temporary;
  const int fd = create_temporary(path, temporary);
  if (fd < 0) fail(path, "cannot create a temporary file beside it", errno);
  std::atomic<int>* pending = register_temporary(temporary);
  const auto give_up = [&](const char* what, int error_number) {
    ::close(fd);
    ::unlink(temporary.c_str());
    unregister_temporary(pending);
    fail(path, what, error_number);
  };
  for (std::size_t written = 0; written < content.size();) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up("write", errno);
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up("flush", errno);
  ::close(fd);
  const bool made = ::link(temporary.c_str(), path.c_str()) == 0;
  const int saved = errno;
  ::unlink(temporary.c_str());
  unregister_temporary(pending);
  if (!made && saved != EEXIST) fail(path, "name the new file", saved);
  return made;
}

std::optional<std::string> write_new_files(const std::vector<std::pair<std::string, std::string>>& files) {
  struct Pending {
    std::string path, temporary;
    std::atomic<int>* slot = nullptr;
    bool linked = false;
  };
  std::vector<Pending> pending;
  pending.reserve(files.size());
  // On any failure, what this call made goes again: the temporary files, and the names
  // already linked (a name taken by another file is never touched).
  const auto undo = [&] {
    for (auto& file : pending) {
      if (file.linked) ::unlink(file.path.c_str());
      ::unlink(file.temporary.c_str());
      unregister_temporary(file.slot);
    }
  };
  for (const auto& [path, content] : files) {
    struct stat existing {};
    if (::lstat(path.c_str(), &existing) == 0) {
      undo();
      return path;
    }
    Pending file{path, {}, nullptr, false};
    const int fd = create_temporary(path, file.temporary);
    if (fd < 0) {
      const int saved = errno;
      undo();
      fail(path, "cannot create a temporary file beside it", saved);
    }
    file.slot = register_temporary(file.temporary);
    pending.push_back(file);
    for (std::size_t written = 0; written < content.size();) {
      const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        const int saved = errno;
        ::close(fd);
        undo();
        fail(path, "write", saved);
      }
      written += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) {
      const int saved = errno;
      undo();
      fail(path, "close", saved);
    }
  }
  // One sync for every file system written to: a sync a file costs a journal commit each.
  std::set<dev_t> synced;
  for (const auto& file : pending) {
    struct stat info {};
    if (::stat(file.temporary.c_str(), &info) != 0) continue;
    if (!synced.insert(info.st_dev).second) continue;
    const int fd = ::open(file.temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::syncfs(fd) != 0) ::sync();
    if (fd >= 0) ::close(fd);
  }
  for (auto& file : pending) {
    if (::link(file.temporary.c_str(), file.path.c_str()) != 0) {
      const int saved = errno;
      undo();
      if (saved == EEXIST) return file.path;
      fail(file.path, "name the new file", saved);
    }
    file.linked = true;
  }
  for (auto& file : pending) {
    ::unlink(file.temporary.c_str());
    unregister_temporary(file.slot);
  }
  return std::nullopt;
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  OutputSet outputs;
  for (const auto& [path, content] : files) {
    outputs.add(path, [&content = content](const OutputSet::Sink& sink) { sink(content); });
  }
  outputs.commit();
}

void make_folders(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw WriteError("cannot make the folder " + folder + ": " + error.message());
}

}  // namespace foon
