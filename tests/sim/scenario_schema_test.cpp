// Tests for the scenario's field lists (sim/scenario/schema*.{h,cpp}): every listed field is
// reachable through --set with a valid value and rejected, naming the override, out of its
// range; --print-config round-trips; docs/scenario_reference.md is the generated reference.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/schema.h"

namespace jointsim::sim::schema {
namespace {

struct Three {
  int a = 0;
  double b = 0.0;
  std::string c;
};
static_assert(AggregateFieldCount<Three>() == 3);
static_assert(AggregateFieldCount<perception::PipelineConfig>() == 13);

/// A leaf field of the scenario and the way from a Scenario to the struct holding it.
struct Leaf {
  std::string path;
  const FieldSpec* spec;
  std::vector<const FieldSpec*> owners;  ///< section fields from the root, outermost first
};

void CollectLeaves(const Schema& schema, const std::string& prefix,
                   std::vector<const FieldSpec*> owners, std::vector<Leaf>& leaves) {
  for (const FieldSpec& field : schema.fields) {
    if (field.type == FieldType::kInternal) continue;
    std::vector<const FieldSpec*> inner = owners;
    inner.push_back(&field);
    if (field.inline_section) {
      CollectLeaves(*field.section, prefix, inner, leaves);
    } else if (field.type == FieldType::kSection) {
      CollectLeaves(*field.section, prefix + field.key + ".", inner, leaves);
    } else {
      leaves.push_back({prefix + field.key, &field, owners});
    }
  }
}

std::vector<Leaf> ScenarioLeaves() {
  std::vector<Leaf> leaves;
  CollectLeaves(ScenarioSchema(), "", {}, leaves);
  return leaves;
}

const void* OwnerIn(const Leaf& leaf, const Scenario& scenario) {
  const void* owner = &scenario;
  for (const FieldSpec* section : leaf.owners) owner = section->Address(owner);
  return owner;
}

std::string Normalised(const std::string& yaml) { return YAML::Dump(YAML::Load(yaml)); }

/// A valid value other than the default, as YAML text.
std::string SampleValue(const FieldSpec& f, const void* owner) {
  if (!f.example.empty()) return f.example;
  const void* member = f.Address(owner);
  const Range& r = f.range;
  switch (f.type) {
    case FieldType::kNumber: {
      const double d = *static_cast<const double*>(member);
      const double up = d + std::min(1.0, 0.5 * (r.hi - d));
      return FormatDouble(r.Contains(up) && up != d ? up : d - std::min(1.0, 0.5 * (d - r.lo)));
    }
    case FieldType::kInteger: {
      const int d = *static_cast<const int*>(member);
      return std::to_string(r.Contains(d + 1) ? d + 1 : d - 1);
    }
    case FieldType::kUnsigned:
      return std::to_string(*static_cast<const uint64_t*>(member) + 1);
    case FieldType::kBool:
      return *static_cast<const bool*>(member) ? "false" : "true";
    case FieldType::kString: {
      const std::string& d = *static_cast<const std::string*>(member);
      if (!f.known) return d + "changed";
      for (const std::string& name : f.known()) {
        if (name != d) return name;
      }
      return d;
    }
    case FieldType::kChoice:
      return f.names[static_cast<size_t>(f.get_choice(owner) + 1) % f.names.size()];
    default:
      return "";
  }
}

/// A value outside the field's range, or "" when it has none.
std::string OutOfRange(const FieldSpec& f) {
  if ((f.type != FieldType::kNumber && f.type != FieldType::kInteger) || !f.range.Bounded())
    return "";
  const Range& r = f.range;
  double value =
      r.lo > -Range::kInf ? (r.lo_open ? r.lo : r.lo - 1.0) : (r.hi_open ? r.hi : r.hi + 1.0);
  if (r.has_sentinel && value == r.sentinel) value -= 1.0;
  return f.type == FieldType::kInteger ? std::to_string(static_cast<long long>(value))
                                       : FormatDouble(value);
}

class ScenarioSchemaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("jointsim_schema_" + std::to_string(getpid()) + "_" + info->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& text, const std::string& name) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(ScenarioSchemaTest, EveryFieldIsSetByItsOverride) {
  // One actor, so that the events example can name it.
  const std::string file = Write("name: x\nactors: [{name: a, lane: 0}]\n", "minimal.yaml");
  const Scenario defaults = LoadScenario(file);
  const std::vector<Leaf> leaves = ScenarioLeaves();
  EXPECT_GT(leaves.size(), 180u);
  for (const Leaf& leaf : leaves) {
    SCOPED_TRACE(leaf.path);
    const std::string value = SampleValue(*leaf.spec, OwnerIn(leaf, defaults));
    ASSERT_FALSE(value.empty()) << "a custom field needs an example";
    const Scenario s = LoadScenario(file, {leaf.path + "=" + value});
    const std::string loaded = FieldValueText(*leaf.spec, OwnerIn(leaf, s));
    EXPECT_NE(loaded, FieldValueText(*leaf.spec, OwnerIn(leaf, defaults))) << value;
    if (leaf.spec->type != FieldType::kCustom) {
      EXPECT_EQ(Normalised(loaded), Normalised(value));
    }
  }
}

TEST_F(ScenarioSchemaTest, EveryRangeIsCheckedAndNamesTheOverride) {
  const std::string file = Write("name: x\n", "minimal.yaml");
  int checked = 0;
  for (const Leaf& leaf : ScenarioLeaves()) {
    const std::string value = OutOfRange(*leaf.spec);
    if (value.empty()) continue;
    SCOPED_TRACE(leaf.path + "=" + value);
    const std::string set = "--set " + leaf.path + "=" + value;
    try {
      LoadScenario(file, {leaf.path + "=" + value});
      ADD_FAILURE() << "accepted";
    } catch (const ScenarioError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(set + ": key '" + leaf.path + "': ", 0), 0u) << message;
      EXPECT_NE(message.find(leaf.spec->range.Violation(std::stod(value))), std::string::npos)
          << message;
    }
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST_F(ScenarioSchemaTest, PrintConfigRoundTrips) {
  const std::string file = Write(R"yaml(name: round_trip
seed: 9
dt_s: 0.1
town: ring
traffic: {vehicles: 3, models: [van, van, truck], idm: {exponent: 3.5}}
ego: {driver: idm, speed_factor: 0.7}
actors:
  - {name: lead, lane: 2, s_m: 10.25, speed_mps: 5}
  - {name: side, ahead_of_ego_m: 20, side: right, model: truck}
events:
  - {at_s: 3, actor: lead, action: change_lane, side: right}
  - {at_s: 1, actor: side, action: brake, decel_mps2: 4.5}
perception:
  source: lidar
  tracker:
    imm: {ca_jerk_noise_mps3: 3, transition: {cv_to_ctrv: 0.05, cv_to_ca: 0.05}}
    reseed_min_length_m: 2
  lshape: {criterion: variance, refine_band_m: 0.15}
lidar: {pattern: uniform, channels: 16, intensity_dropoff: {enabled: true}}
render: {views: [chase], points: label}
output: {dir: "", trace: false}
expect:
  collisions.npc_npc: {max: 0}
  ego.mean_speed_mps: {min: 0.1, max: 20}
)yaml",
                                 "round_trip.yaml");
  const Scenario first = LoadScenario(file, {"planner.f_safe=1.75"});
  const std::string printed = ScenarioToYaml(first);
  const Scenario second = LoadScenario(Write(printed, "printed.yaml"));
  EXPECT_EQ(ScenarioToYaml(second), printed);
  EXPECT_EQ(second.planner.f_safe, 1.75);
  EXPECT_EQ(second.perception.pipeline.tracker.imm.noise.ca_jerk_noise_mps3, 3.0);
  EXPECT_EQ(second.perception.pipeline.tracker.imm.transition.cv_to_ctrv, 0.05);
  EXPECT_EQ(second.perception.pipeline.lshape.criterion, perception::LShapeCriterion::kVariance);
  ASSERT_EQ(second.events.size(), 2u);
  EXPECT_EQ(second.events[0].action, EventAction::kBrake);  // sorted by time
  EXPECT_EQ(second.events[1].side, LaneSide::kRight);
  EXPECT_EQ(second.actors[1].side, LaneSide::kRight);
  EXPECT_EQ(second.traffic.models, (std::vector<std::string>{"van", "van", "truck"}));
  EXPECT_TRUE(second.render.enabled);
  EXPECT_TRUE(second.UsesLidar());
  EXPECT_EQ(second.expect.size(), 2u);
  // Without a lidar block and with ground truth, none is printed (so none comes back).
  const Scenario plain = LoadScenario(Write("name: p\n", "plain.yaml"));
  const Scenario plain_again = LoadScenario(Write(ScenarioToYaml(plain), "plain2.yaml"));
  EXPECT_FALSE(plain_again.UsesLidar());
  EXPECT_FALSE(plain_again.render.enabled);
  EXPECT_EQ(ScenarioToYaml(plain_again), ScenarioToYaml(plain));
}

TEST_F(ScenarioSchemaTest, ShippedScenariosRoundTrip) {
  int count = 0;
  for (const char* folder : {"scenarios", "scenarios/ci"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(JOINTSIM_SOURCE_DIR) / folder)) {
      if (entry.path().extension() != ".yaml") continue;
      SCOPED_TRACE(entry.path().string());
      const std::string printed = ScenarioToYaml(LoadScenario(entry.path().string()));
      EXPECT_EQ(ScenarioToYaml(LoadScenario(Write(printed, "printed.yaml"))), printed);
      ++count;
    }
  }
  EXPECT_GT(count, 5);
}

TEST(ScenarioReference, DocsFileIsUpToDate) {
  const std::string path = std::string(JOINTSIM_SOURCE_DIR) + "/docs/scenario_reference.md";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == ScenarioReference())
      << path << " is out of date; regenerate it with\n"
      << "  build/sim/jointsim validate --print-reference > docs/scenario_reference.md";
}

}  // namespace
}  // namespace jointsim::sim::schema
