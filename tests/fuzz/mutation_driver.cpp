// The mutation fuzzer of the default build: every corpus file, then N mutants, through
// checkInput. A crash, an abort (a finding), or an input that takes longer than the time limit
// leaves the input that caused it in the finding file and a non-zero status.
//
//   fuzz_input_mutations [--executions N] [--seed S] [--timeout SECONDS] [--finding FILE] CORPUS...
//   (CORPUS: .yaml files or directories of them)
#include <fcntl.h>
#include <sys/resource.h>
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "input_check.hpp"
#include "input_file.hpp"
#include "input_mutator.hpp"

namespace {

namespace fs = std::filesystem;

// Written by the signal handler: the input under test and where to put it.
const std::string* currentInput = nullptr;
char findingFile[4096] = "fuzz-finding.yaml";

extern "C" void saveInputAndDie(int signal) {
  const int fd = ::open(findingFile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0 && currentInput) {
    ssize_t written = ::write(fd, currentInput->data(), currentInput->size());
    (void)written;
    ::close(fd);
  }
  const char* note = signal == SIGALRM ? "FINDING: the input took longer than the time limit (a hang)\n"
                                       : "fuzz_input_mutations: the input is saved in the finding file\n";
  ssize_t written = ::write(2, note, std::strlen(note));
  (void)written;
  std::signal(signal == SIGALRM ? SIGABRT : signal, SIG_DFL);
  std::raise(signal == SIGALRM ? SIGABRT : signal);
}

void collectKeys(const Teuchos::ParameterList& list, std::set<std::string>& keys) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    keys.insert(list.name(it));
    if (list.entry(it).isList()) collectKeys(Teuchos::getValue<Teuchos::ParameterList>(list.entry(it)), keys);
  }
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  long executions = 10000;
  unsigned seed = 1;
  unsigned timeout = 20;
  std::vector<std::string> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--executions" && i + 1 < argc) executions = std::stol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (a == "--timeout" && i + 1 < argc) timeout = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (a == "--finding" && i + 1 < argc) std::strncpy(findingFile, argv[++i], sizeof findingFile - 1);
    else if (fs::is_directory(a)) {
      std::set<fs::path> files;  // sorted: the same corpus order everywhere
      for (const auto& e : fs::directory_iterator(a))
        if (e.path().extension() == ".yaml") files.insert(e.path());
      for (const auto& f : files) corpus.push_back(contents(f));
    } else if (fs::is_regular_file(a)) {
      corpus.push_back(contents(a));
    } else {
      std::cerr << "fuzz_input_mutations: '" << a << "' is neither an option, a .yaml file nor a directory\n";
      return 2;
    }
  }
  // An input that makes the validator allocate without bound ends in std::bad_alloc (a finding).
  // (Not under AddressSanitizer, whose shadow memory reserves terabytes of address space.)
#if !defined(__SANITIZE_ADDRESS__)
  const rlimit memory{rlim_t(4) << 30, rlim_t(4) << 30};
  ::setrlimit(RLIMIT_AS, &memory);
#endif
  for (int s : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL, SIGALRM}) std::signal(s, saveInputAndDie);

  std::set<std::string> keySet;
  collectKeys(mesofrac::app::inputSchema().root(), keySet);
  keySet.insert("mesofrac");
  mesofrac::fuzz::InputMutator mutator(corpus, std::vector<std::string>(keySet.begin(), keySet.end()), seed);

  long valid = 0, refused = 0, corpusValid = 0;
  const auto start = std::chrono::steady_clock::now();
  auto check = [&](const std::string& text) {
    currentInput = &text;
    ::alarm(timeout);
    const auto outcome = mesofrac::fuzz::checkInput(text);
    ::alarm(0);
    currentInput = nullptr;
    (outcome == mesofrac::fuzz::Outcome::Valid ? valid : refused) += 1;
    return outcome;
  };
  for (const auto& text : corpus) corpusValid += check(text) == mesofrac::fuzz::Outcome::Valid;
  for (long n = 0; n < executions; ++n) {
    const std::string text = mutator.next();
    if (check(text) == mesofrac::fuzz::Outcome::Valid) mutator.keep(text);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "fuzz_input_mutations: " << corpus.size() << " corpus files (" << corpusValid << " valid), " << executions
            << " mutants, seed " << seed << ": " << valid << " valid, " << refused << " refused with one line, 0 findings, "
            << mutator.poolSize() << " texts in the pool, " << seconds << " s\n";
  MPI_Finalize();
  return 0;
}
