#include "harness/run/code_registry.h"

#include "demcheck/bullet/bullet.h"
#include "demcheck/chrono/chrono.h"
#include "harness/scenario/data_dir.h"
#include "demcheck/lammps/lammps.h"
#include "demcheck/yade/yade.h"

namespace demcheck {

namespace {

// Chrono's recorded runs: references/chrono/data of the data folder (data_dir.h). Without a data
// folder the lookup's message stands in for the path, so that the code's missing check (and a
// verify that needs the recorded runs) says what was looked for; listing the codes never fails.
std::string recorded_chrono_data() {
  try {
    return chrono_data_dir();
  } catch (const DataDirError& e) {
    return e.what();
  }
}

}  // namespace

// One entry a code: adding a code is its folder under references/ and its line here.
std::vector<ReferenceCode> registered_codes() {
  std::vector<std::vector<ReferenceCode>> entries = {
      lammps::reference_codes(),
      {yade::reference_code()},
      {bullet::reference_code()},
      {chrono::reference_code(recorded_chrono_data())},
  };
  std::vector<ReferenceCode> codes;
  for (auto& entry : entries)
    for (ReferenceCode& code : entry) codes.push_back(std::move(code));
  return codes;
}

std::vector<ReferenceCode> reference_codes() {
  std::vector<ReferenceCode> live;
  for (ReferenceCode& code : registered_codes())
    if (code.run_group) live.push_back(std::move(code));
  return live;
}

std::vector<ReferenceCode> recorded_codes() {
  std::vector<ReferenceCode> recorded;
  for (ReferenceCode& code : registered_codes())
    if (code.recorded) recorded.push_back(std::move(code));
  return recorded;
}

std::string code_names(bool live_only) {
  std::string names;
  std::string last;
  for (const ReferenceCode& code : live_only ? reference_codes() : registered_codes()) {
    if (code.name == last) continue;  // variants of one code
    names += (names.empty() ? "" : ", ") + code.name;
    last = code.name;
  }
  return names;
}

}  // namespace demcheck
