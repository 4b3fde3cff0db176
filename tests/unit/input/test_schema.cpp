// mesofrac::input: the schema fills defaults, refuses unknown keys, wrong types, bad values and
// missing required keys with one message naming the key path, and YAML syntax errors with one line.
#include <gtest/gtest.h>

#include <sstream>

#include "mesofrac/input/input_error.hpp"
#include "mesofrac/input/schema.hpp"

using namespace mesofrac::input;

namespace {

Schema smallSchema() {
  Schema s("mesofrac");
  Schema::declare(s.root(), "Job", std::string("a"), "which job", oneOf({"a", "b"}));
  Teuchos::ParameterList& section = s.root().sublist("Section", false, "a section");
  Schema::declare(section, "Length", 0.5, "a length, m", positiveReal());
  Schema::declare(section, "Count", 3, "a count", integerInRange(1, 10));
  Schema::declare(section, "Flag", false, "a flag", boolean());
  s.require("Section/Length", "b");
  return s;
}

std::string errorOf(const std::string& yaml) {
  try {
    smallSchema().validate(parseYaml(yaml, "test.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Schema, FillsDefaultsAndKeepsGivenValues) {
  const Teuchos::ParameterList p = smallSchema().validate(parseYaml("mesofrac:\n  Section:\n    Count: 7\n", "test.yaml"));
  EXPECT_EQ(p.get<std::string>("Job"), "a");
  EXPECT_EQ(p.sublist("Section").get<int>("Count"), 7);
  EXPECT_EQ(p.sublist("Section").get<double>("Length"), 0.5);
  EXPECT_FALSE(p.sublist("Section").get<bool>("Flag"));
}

TEST(Schema, RefusesWithOneMessageNamingTheKey) {
  const std::string unknown = errorOf("mesofrac:\n  Section:\n    Lenght: 1\n");
  EXPECT_NE(unknown.find("'mesofrac/Section/Lenght': got an unknown key"), std::string::npos) << unknown;
  const std::string type = errorOf("mesofrac:\n  Section:\n    Count: many\n");
  EXPECT_NE(type.find("'mesofrac/Section/Count': got 'many'; must be an integer"), std::string::npos) << type;
  const std::string range = errorOf("mesofrac:\n  Section:\n    Count: 11\n");
  EXPECT_NE(range.find("'mesofrac/Section/Count': got 11"), std::string::npos) << range;
  const std::string negative = errorOf("mesofrac:\n  Section:\n    Length: -1\n");
  EXPECT_NE(negative.find("'mesofrac/Section/Length': got -1; must be a number > 0"), std::string::npos) << negative;
  const std::string choice = errorOf("mesofrac:\n  Job: c\n");
  EXPECT_NE(choice.find("'mesofrac/Job': got 'c'; must be one of: 'a', 'b'"), std::string::npos) << choice;
  const std::string required = errorOf("mesofrac:\n  Job: b\n");
  EXPECT_NE(required.find("'mesofrac/Section/Length': got nothing (the key is missing); this key is required"), std::string::npos)
      << required;
  for (const std::string& m : {unknown, type, range, negative, choice, required}) EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(Schema, YamlSyntaxErrorIsOneLineNamingTheFile) {
  const std::string m = errorOf("mesofrac:\n  Section: [\n    Count: 1\n");
  EXPECT_NE(m.find("test.yaml"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(Schema, DocumentationListsEveryKeyWithItsDefault) {
  std::ostringstream out;
  smallSchema().printDocumentation(out);
  for (const char* key : {"Job", "Section", "Length", "Count", "Flag"}) EXPECT_NE(out.str().find(key), std::string::npos) << key;
  EXPECT_NE(out.str().find("a length, m"), std::string::npos);
}

TEST(InputError, NumberTextShowsTwelveSignificantDigitsWithoutTrailingZeros) {
  EXPECT_EQ(numberText(0.05), "0.05");
  EXPECT_EQ(numberText(2e-6), "2e-06");
  EXPECT_EQ(numberText(1.0 / 3.0), "0.333333333333");
}
