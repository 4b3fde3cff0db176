#pragma once
// Files are first written under a temporary name in the same directory and renamed into
// place only when complete, so a crash or a rejected input never leaves a half-written result.
#include <fstream>
#include <string>
#include <vector>

namespace mesofrac::io {

/// The final name of a temporary file (NAME.partial.PID -> NAME); other names unchanged. Error
/// messages name the file the user asked for.
std::string finalNameOf(const std::string& temporaryName);

/// Closes a text file written through AtomicOutput and throws io::OutputError naming the final
/// file and the system's reason if anything could not be written (a full disk shows only here).
void closeChecked(std::ofstream& out, const std::string& temporaryName);

class AtomicOutput {
 public:
  /// Registers the final names; nothing is created yet. Temporary files of these names left by
  /// processes that no longer run are removed.
  explicit AtomicOutput(std::vector<std::string> finalNames);
  /// Removes the temporary files if commit() was not reached.
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// The temporary name to write the i-th file under.
  const std::string& temporaryName(std::size_t i) const { return temporary_.at(i); }
  const std::string& finalName(std::size_t i) const { return final_.at(i); }

  /// Renames every temporary file to its final name (each rename is atomic on POSIX).
  void commit();

 private:
  std::vector<std::string> final_;
  std::vector<std::string> temporary_;
  bool committed_ = false;
};

}  // namespace mesofrac::io
