#include "mesofrac/input/validators.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <cmath>
#include <sstream>

namespace mesofrac::input {

namespace {

bool isInteger(const Teuchos::any& a) { return a.type() == typeid(int) || a.type() == typeid(long long); }
long long asInteger(const Teuchos::any& a) {
  return a.type() == typeid(int) ? Teuchos::any_cast<int>(a) : Teuchos::any_cast<long long>(a);
}
bool isReal(const Teuchos::any& a) { return a.type() == typeid(double) || isInteger(a); }
double asReal(const Teuchos::any& a) {
  return a.type() == typeid(double) ? Teuchos::any_cast<double>(a) : static_cast<double>(asInteger(a));
}

std::string number(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

std::string intervalText(double low, bool lowIn, double high, bool highIn) {
  const bool hasLow = std::isfinite(low), hasHigh = std::isfinite(high);
  if (hasLow && !hasHigh) return (lowIn ? ">= " : "> ") + number(low);
  if (!hasLow && hasHigh) return (highIn ? "<= " : "< ") + number(high);
  if (!hasLow && !hasHigh) return "finite";
  return std::string("in ") + (lowIn ? "[" : "(") + number(low) + ", " + number(high) + (highIn ? "]" : ")");
}

bool inInterval(double x, double low, bool lowIn, double high, bool highIn) {
  if (!std::isfinite(x)) return false;
  const bool okLow = lowIn ? x >= low : x > low;
  const bool okHigh = highIn ? x <= high : x < high;
  return okLow && okHigh;
}

class RealRange final : public Validator {
 public:
  RealRange(double low, bool lowIn, double high, bool highIn) : low_(low), high_(high), lowIn_(lowIn), highIn_(highIn) {}
  std::string rule() const override { return "a number " + intervalText(low_, lowIn_, high_, highIn_); }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    const auto& a = e.getAny();
    if (!isReal(a) || !inInterval(asReal(a), low_, lowIn_, high_, highIn_)) return "must be " + rule();
    return "";
  }
  Teuchos::ParameterEntry normalized(const Teuchos::ParameterEntry& e) const override {
    Teuchos::ParameterEntry out = e;
    out.setValue(asReal(e.getAny()), false, e.docString(), e.validator());
    return out;
  }

 private:
  double low_, high_;
  bool lowIn_, highIn_;
};

class IntegerRange final : public Validator {
 public:
  IntegerRange(long long low, long long high) : low_(low), high_(high) {}
  std::string rule() const override {
    return "an integer in [" + std::to_string(low_) + ", " + std::to_string(high_) + "]";
  }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    const auto& a = e.getAny();
    if (!isInteger(a) || asInteger(a) < low_ || asInteger(a) > high_) return "must be " + rule();
    return "";
  }
  Teuchos::ParameterEntry normalized(const Teuchos::ParameterEntry& e) const override {
    Teuchos::ParameterEntry out = e;
    out.setValue(static_cast<int>(asInteger(e.getAny())), false, e.docString(), e.validator());
    return out;
  }

 private:
  long long low_, high_;
};

class Choice final : public Validator {
 public:
  explicit Choice(std::vector<std::string> choices) : choices_(std::move(choices)) {}
  std::string rule() const override {
    std::string s = "one of: ";
    for (std::size_t i = 0; i < choices_.size(); ++i) s += (i ? ", '" : "'") + choices_[i] + "'";
    return s;
  }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    const auto& a = e.getAny();
    if (a.type() == typeid(std::string))
      for (const auto& c : choices_)
        if (Teuchos::any_cast<std::string>(a) == c) return "";
    return "must be " + rule();
  }
  ValidStringsList validStringValues() const override {
    return Teuchos::rcp(new Teuchos::Array<std::string>(choices_.begin(), choices_.end()));
  }

 private:
  std::vector<std::string> choices_;
};

class RealList final : public Validator {
 public:
  RealList(int size, double low, bool lowIn, double high, bool highIn)
      : size_(size), low_(low), high_(high), lowIn_(lowIn), highIn_(highIn) {}
  std::string rule() const override {
    return (size_ >= 0 ? "a list of " + std::to_string(size_) + " numbers" : std::string("a list of numbers")) +
           ", each " + intervalText(low_, lowIn_, high_, highIn_);
  }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    std::vector<double> v;
    if (!values(e.getAny(), v) || (size_ >= 0 && static_cast<int>(v.size()) != size_)) return "must be " + rule();
    for (double x : v)
      if (!inInterval(x, low_, lowIn_, high_, highIn_)) return "must be " + rule();
    return "";
  }
  Teuchos::ParameterEntry normalized(const Teuchos::ParameterEntry& e) const override {
    std::vector<double> v;
    values(e.getAny(), v);
    Teuchos::ParameterEntry out = e;
    out.setValue(Teuchos::Array<double>(v.begin(), v.end()), false, e.docString(), e.validator());
    return out;
  }

 private:
  static bool values(const Teuchos::any& a, std::vector<double>& v) {
    if (a.type() == typeid(Teuchos::Array<double>)) {
      const auto& x = Teuchos::any_cast<Teuchos::Array<double>>(a);
      v.assign(x.begin(), x.end());
      return true;
    }
    if (a.type() == typeid(Teuchos::Array<int>)) {
      const auto& x = Teuchos::any_cast<Teuchos::Array<int>>(a);
      v.assign(x.begin(), x.end());
      return true;
    }
    if (a.type() == typeid(Teuchos::Array<long long>)) {
      const auto& x = Teuchos::any_cast<Teuchos::Array<long long>>(a);
      for (auto i : x) v.push_back(static_cast<double>(i));
      return true;
    }
    return false;
  }
  int size_;
  double low_, high_;
  bool lowIn_, highIn_;
};

class IntegerList final : public Validator {
 public:
  IntegerList(int size, long long low, long long high) : size_(size), low_(low), high_(high) {}
  std::string rule() const override {
    return (size_ >= 0 ? "a list of " + std::to_string(size_) + " integers" : std::string("a list of integers")) +
           ", each in [" + std::to_string(low_) + ", " + std::to_string(high_) + "]";
  }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    const auto& a = e.getAny();
    if (a.type() != typeid(Teuchos::Array<int>)) {
      // An empty YAML list [] may come back with another element type.
      if (size_ < 0 && isEmptyArray(a)) return "";
      return "must be " + rule();
    }
    const auto& x = Teuchos::any_cast<Teuchos::Array<int>>(a);
    if (size_ >= 0 && static_cast<int>(x.size()) != size_) return "must be " + rule();
    for (int i : x)
      if (i < low_ || i > high_) return "must be " + rule();
    return "";
  }
  Teuchos::ParameterEntry normalized(const Teuchos::ParameterEntry& e) const override {
    if (e.getAny().type() == typeid(Teuchos::Array<int>)) return e;
    Teuchos::ParameterEntry out = e;
    out.setValue(Teuchos::Array<int>(), false, e.docString(), e.validator());
    return out;
  }

 private:
  static bool isEmptyArray(const Teuchos::any& a) {
    if (a.type() == typeid(Teuchos::Array<double>)) return Teuchos::any_cast<Teuchos::Array<double>>(a).empty();
    if (a.type() == typeid(Teuchos::Array<std::string>)) return Teuchos::any_cast<Teuchos::Array<std::string>>(a).empty();
    return false;
  }
  int size_;
  long long low_, high_;
};

class StringList final : public Validator {
 public:
  explicit StringList(bool nonEmpty) : nonEmpty_(nonEmpty) {}
  std::string rule() const override { return nonEmpty_ ? "a non-empty list of non-empty texts" : "a list of non-empty texts"; }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    const auto& a = e.getAny();
    if (a.type() != typeid(Teuchos::Array<std::string>)) {
      // An empty YAML list [] may come back with another element type.
      if (!nonEmpty_ && isEmptyArray(a)) return "";
      return "must be " + rule();
    }
    const auto& x = Teuchos::any_cast<Teuchos::Array<std::string>>(a);
    if (nonEmpty_ && x.empty()) return "must be " + rule();
    for (const std::string& t : x)
      if (t.empty()) return "must be " + rule();
    return "";
  }
  Teuchos::ParameterEntry normalized(const Teuchos::ParameterEntry& e) const override {
    if (e.getAny().type() == typeid(Teuchos::Array<std::string>)) return e;
    Teuchos::ParameterEntry out = e;
    out.setValue(Teuchos::Array<std::string>(), false, e.docString(), e.validator());
    return out;
  }

 private:
  static bool isEmptyArray(const Teuchos::any& a) {
    if (a.type() == typeid(Teuchos::Array<double>)) return Teuchos::any_cast<Teuchos::Array<double>>(a).empty();
    if (a.type() == typeid(Teuchos::Array<int>)) return Teuchos::any_cast<Teuchos::Array<int>>(a).empty();
    return false;
  }
  bool nonEmpty_;
};

class Boolean final : public Validator {
 public:
  std::string rule() const override { return "true or false"; }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    return e.getAny().type() == typeid(bool) ? "" : "must be " + rule();
  }
};

class NonEmptyString final : public Validator {
 public:
  std::string rule() const override { return "a non-empty text"; }
  std::string check(const Teuchos::ParameterEntry& e) const override {
    const auto& a = e.getAny();
    return a.type() == typeid(std::string) && !Teuchos::any_cast<std::string>(a).empty() ? "" : "must be " + rule();
  }
};

}  // namespace

void Validator::printDoc(const std::string& docString, std::ostream& out) const {
  out << "# " << docString << "\n# allowed: " << rule() << "\n";
}

void Validator::validate(const Teuchos::ParameterEntry& entry, const std::string& paramName,
                         const std::string& sublistName) const {
  const std::string problem = check(entry);
  TEUCHOS_TEST_FOR_EXCEPTION(!problem.empty(), Teuchos::Exceptions::InvalidParameterValue,
                             "'" << sublistName << "/" << paramName << "' " << problem);
}

Teuchos::RCP<const Validator> realInRange(double low, bool lowInclusive, double high, bool highInclusive) {
  return Teuchos::rcp(new RealRange(low, lowInclusive, high, highInclusive));
}
Teuchos::RCP<const Validator> integerInRange(long long low, long long high) {
  return Teuchos::rcp(new IntegerRange(low, high));
}
Teuchos::RCP<const Validator> oneOf(std::vector<std::string> choices) {
  return Teuchos::rcp(new Choice(std::move(choices)));
}
Teuchos::RCP<const Validator> realArray(int size, double low, bool lowInclusive, double high, bool highInclusive) {
  return Teuchos::rcp(new RealList(size, low, lowInclusive, high, highInclusive));
}
Teuchos::RCP<const Validator> integerArray(int size, long long low, long long high) {
  return Teuchos::rcp(new IntegerList(size, low, high));
}
Teuchos::RCP<const Validator> stringArray(bool nonEmpty) { return Teuchos::rcp(new StringList(nonEmpty)); }
Teuchos::RCP<const Validator> boolean() { return Teuchos::rcp(new Boolean()); }
Teuchos::RCP<const Validator> nonEmptyString() { return Teuchos::rcp(new NonEmptyString()); }

}  // namespace mesofrac::input
