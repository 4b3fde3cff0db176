#include "mesofrac/input/schema.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_YamlParameterListCoreHelpers.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "mesofrac/input/input_error.hpp"

namespace mesofrac::input {

namespace {

std::string keysOf(const Teuchos::ParameterList& list) {
  std::string s;
  for (auto it = list.begin(); it != list.end(); ++it) s += (s.empty() ? "'" : ", '") + list.name(it) + "'";
  return s.empty() ? "(none)" : s;
}

const Validator* validatorOf(const Teuchos::ParameterEntry& entry) {
  return dynamic_cast<const Validator*>(entry.validator().get());
}

// Walks the user's list against the valid list, writing normalised values into `effective`
// (which starts as a copy of the defaults).
void walk(const Teuchos::ParameterList& user, const Teuchos::ParameterList& valid, Teuchos::ParameterList& effective,
          const std::string& path) {
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string& name = user.name(it);
    const std::string keyPath = path + "/" + name;
    const Teuchos::ParameterEntry& entry = user.entry(it);
    const Teuchos::ParameterEntry* validEntry = valid.getEntryPtr(name);
    if (!validEntry) throw InputError(keyPath, "an unknown key", "allowed keys here: " + keysOf(valid));
    if (validEntry->isList()) {
      if (!entry.isList()) throw InputError(keyPath, "the value " + entryText(entry), "expected a block of keys (one of: " + keysOf(Teuchos::getValue<Teuchos::ParameterList>(*validEntry)) + ")");
      walk(Teuchos::getValue<Teuchos::ParameterList>(entry), Teuchos::getValue<Teuchos::ParameterList>(*validEntry),
           effective.sublist(name), keyPath);
      continue;
    }
    if (entry.isList()) throw InputError(keyPath, "a block of keys", "expected a single value");
    const Validator* validator = validatorOf(*validEntry);
    if (!validator) throw std::logic_error("schema entry '" + keyPath + "' has no mesofrac validator");
    const std::string problem = validator->check(entry);
    if (!problem.empty()) throw InputError(keyPath, entryText(entry), problem);
    Teuchos::ParameterEntry normalized = validator->normalized(entry);
    normalized.setDocString(validEntry->docString());
    normalized.setValidator(validEntry->validator());
    effective.setEntry(name, normalized);
  }
}

bool hasPath(const Teuchos::ParameterList& list, const std::string& path) {
  const auto slash = path.find('/');
  const std::string head = path.substr(0, slash);
  if (!list.isParameter(head)) return false;
  if (slash == std::string::npos) return true;
  return list.isSublist(head) && hasPath(list.sublist(head), path.substr(slash + 1));
}

const Teuchos::ParameterEntry* findEntry(const Teuchos::ParameterList& list, const std::string& path) {
  const auto slash = path.find('/');
  const std::string head = path.substr(0, slash);
  if (slash == std::string::npos) return list.getEntryPtr(head);
  return list.isSublist(head) ? findEntry(list.sublist(head), path.substr(slash + 1)) : nullptr;
}

using Required = std::set<std::pair<std::string, std::string>>;

std::string requiredNote(const Required& required, const std::string& path) {
  std::string jobs;
  for (const auto& [p, job] : required)
    if (p == path) jobs += (jobs.empty() ? "" : ", ") + (job.empty() ? std::string("every job") : "Job: " + job);
  return jobs.empty() ? "" : "    # REQUIRED (" + jobs + ")";
}

void document(const Teuchos::ParameterList& list, const Required& required, const std::string& path, int depth,
              std::ostream& out) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const std::string keyPath = path.empty() ? name : path + "/" + name;
    const Teuchos::ParameterEntry& e = list.entry(it);
    if (e.isList()) {
      out << indent << name << ":\n";
      document(Teuchos::getValue<Teuchos::ParameterList>(e), required, keyPath, depth + 1, out);
      continue;
    }
    const Validator* v = validatorOf(e);
    out << indent << name << ": " << entryText(e) << requiredNote(required, keyPath) << "\n";
    out << indent << "    # " << e.docString() << "\n";
    if (v) out << indent << "    # allowed: " << v->rule() << "\n";
  }
}

}  // namespace

Schema::Schema(const std::string& rootName) : valid_(Teuchos::rcp(new Teuchos::ParameterList(rootName))) {}

Teuchos::ParameterList Schema::validate(const Teuchos::ParameterList& user) const {
  if (user.name() != valid_->name())
    throw InputError(user.name(), "a file whose top-level key is '" + user.name() + "'",
                     "the top-level key must be '" + valid_->name() + ":'");
  Teuchos::ParameterList effective(*valid_);
  walk(user, *valid_, effective, valid_->name());
  const std::string job = user.isParameter("Job") && user.isType<std::string>("Job") ? user.get<std::string>("Job")
                        : valid_->isParameter("Job")                                   ? valid_->get<std::string>("Job")
                                                                                       : std::string();
  for (const auto& [path, forJob] : required_)
    if ((forJob.empty() || forJob == job) && !hasPath(user, path)) {
      const Teuchos::ParameterEntry* e = findEntry(*valid_, path);
      const Validator* v = e ? validatorOf(*e) : nullptr;
      throw InputError(valid_->name() + "/" + path, "nothing (the key is missing)",
                       "this key is required: " + (e ? e->docString() : std::string()) + (v ? " (" + v->rule() + ")" : ""));
    }
  return effective;
}

void Schema::printDocumentation(std::ostream& out) const {
  out << valid_->name() << ":\n";
  document(*valid_, required_, "", 1, out);
}

namespace {

// The keys written at column 0, with their line numbers. Teuchos' reader keeps only one top-level
// block and drops top-level scalars silently, so a key misplaced beside the root would be lost.
std::vector<std::pair<std::string, int>> topLevelKeys(const std::string& text, const std::string& fileName) {
  std::vector<std::pair<std::string, int>> keys;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.empty() || line[0] == ' ' || line[0] == '\t' || line[0] == '\r' || line[0] == '#' || line[0] == '%') continue;
    if (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) continue;
    if (line[0] == '{' || line[0] == '[' || line[0] == '-' || line[0] == '?')
      throw InputError("cannot read '" + fileName + "': line " + std::to_string(number) +
                       " starts a top-level flow, list or complex key; write the input as one block, 'mesofrac:' on its own line "
                       "and every key indented below it");
    std::string key;
    if (line[0] == '"' || line[0] == '\'') {
      const auto close = line.find(line[0], 1);
      key = line.substr(1, close == std::string::npos ? std::string::npos : close - 1);
    } else {
      key = line.substr(0, line.find(':'));
      while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    }
    keys.emplace_back(key, number);
  }
  return keys;
}

// The user's part of a Teuchos YAML error: where, and what (a duplicate key, the expected token),
// without the parser's source location, throw counters, states and lexer dumps.
std::string yamlProblem(const std::string& what) {
  std::vector<std::string> lines;
  std::istringstream in(what);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // The parser echoes the offending line with a caret below it: neither is a message.
  for (std::size_t i = 1; i < lines.size(); ++i)
    if (!lines[i].empty() && lines[i].find_first_not_of(" ^") == std::string::npos) lines[i - 1] = lines[i] = "";
  std::string where, problem;
  for (std::string line : lines) {
    if (line.rfind("error: ", 0) == 0) line = line.substr(7);
    if (line == "Error!") continue;  // a failed assertion of the reader: no text
    if (line.empty() || line.rfind("./", 0) == 0 || line.rfind("/", 0) == 0 || line.rfind("Throw ", 0) == 0 ||
        line.rfind("Parser was in state", 0) == 0)
      continue;
    if (line.rfind("Lexer text", 0) == 0) break;  // the raw text follows, over several lines
    const auto of = line.find(" of parseYamlStream");
    if (where.empty() && of != std::string::npos) {
      where = line.substr(0, of);
      continue;
    }
    const auto twice = line.find("\" already exists in list");
    if (line.rfind("Parameter \"", 0) == 0 && twice != std::string::npos) {
      problem += (problem.empty() ? "" : " ") + std::string("the key '") + line.substr(11, twice - 11) + "' is given twice in one block";
      continue;
    }
    if (line.rfind("Can't specify multiple top-level ParameterLists", 0) == 0)
      line = "more than one top-level block (an input is one block, 'mesofrac:', with every key indented below it)";
    problem += (problem.empty() ? "" : " ") + line;
  }
  if (problem.empty() && where.empty())
    problem = "not one block of keys under a top-level key ('mesofrac:' and the keys indented below it)";
  if (where.empty() || problem.empty()) return where + problem;
  return problem.empty() ? where : where + ": " + problem;
}

}  // namespace

Teuchos::ParameterList parseYaml(const std::string& text, const std::string& fileName) {
  try {
    Teuchos::RCP<Teuchos::ParameterList> list = Teuchos::getParametersFromYamlString(text);
    const auto keys = topLevelKeys(text, fileName);
    for (const auto& [key, line] : keys)
      if (key != list->name())
        throw InputError("cannot read '" + fileName + "': line " + std::to_string(line) + " holds the top-level key '" + key +
                         "' beside '" + list->name() + "'; an input is one block, '" + list->name() +
                         ":', with every key indented below it");
    return *list;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("cannot read '" + fileName + "' as YAML: " + yamlProblem(e.what()));
  }
}

std::string toYaml(const Teuchos::ParameterList& list) {
  std::ostringstream s;
  s.setf(std::ios::showpoint);  // so that doubles stay doubles when read back
  s.precision(17);
  Teuchos::writeParameterListToYamlOStream(list, s);
  return s.str();
}

std::string entryText(const Teuchos::ParameterEntry& entry) {
  std::ostringstream s;
  s.precision(12);
  const auto& a = entry.getAny();
  auto list = [&s](const auto& values, bool quote) {
    s << "[";
    for (std::size_t i = 0; i < values.size(); ++i) s << (i ? ", " : "") << (quote ? "'" : "") << values[i] << (quote ? "'" : "");
    s << "]";
  };
  if (a.type() == typeid(std::string)) {
    s << "'" << Teuchos::any_cast<std::string>(a) << "'";
  } else if (a.type() == typeid(bool)) {
    s << (Teuchos::any_cast<bool>(a) ? "true" : "false");
  } else if (a.type() == typeid(double)) {
    s << Teuchos::any_cast<double>(a);
  } else if (a.type() == typeid(Teuchos::Array<double>)) {
    list(Teuchos::any_cast<Teuchos::Array<double>>(a), false);
  } else if (a.type() == typeid(Teuchos::Array<int>)) {
    list(Teuchos::any_cast<Teuchos::Array<int>>(a), false);
  } else if (a.type() == typeid(Teuchos::Array<std::string>)) {
    list(Teuchos::any_cast<Teuchos::Array<std::string>>(a), true);
  } else {
    s << a;
  }
  return s.str();
}

}  // namespace mesofrac::input
