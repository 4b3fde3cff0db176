#include "mesofrac/input/schema.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_YamlParameterListCoreHelpers.hpp>
#include <sstream>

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

Teuchos::ParameterList parseYaml(const std::string& text, const std::string& fileName) {
  try {
    Teuchos::RCP<Teuchos::ParameterList> list = Teuchos::getParametersFromYamlString(text);
    return *list;
  } catch (const std::exception& e) {
    std::string what = e.what();
    const auto newline = what.find('\n');
    std::string first = what.substr(0, newline);
    // Teuchos prefixes its messages with the source location; keep the part after it.
    const auto marker = first.rfind(":\n");
    if (marker != std::string::npos) first = first.substr(marker + 2);
    std::string rest = newline == std::string::npos ? "" : what.substr(newline + 1);
    const auto nl2 = rest.find('\n');
    rest = rest.substr(0, nl2);
    throw InputError("cannot read '" + fileName + "' as YAML: " + (rest.empty() ? first : first + " " + rest));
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
