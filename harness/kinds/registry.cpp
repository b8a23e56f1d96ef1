// The registry of test kinds: one line per kind, in the order they are listed. Each line names a
// folder harness/kinds/<name>/ whose kind.cpp defines demcheck::kinds::<name>::kind(); adding a kind
// is that folder and one line here. A list macro, so that the one line both declares the folder's
// function and puts its row in the table (the harness is a static library: a row that registered
// itself from its own file would be dropped by the linker).
#include "harness/kinds/kinds.h"

#define DEMCHECK_KINDS(KIND) \
  KIND(stack)                \
  KIND(cohesion)             \
  KIND(normal_impact)        \
  KIND(oblique_impact)       \
  KIND(sliding)              \
  KIND(rolling)              \
  KIND(spinning)             \
  KIND(settling)             \
  /* a new kind: one line above this one */

namespace demcheck::kinds {

#define DEMCHECK_DECLARE_KIND(folder) \
  namespace folder {                  \
  Kind kind();                        \
  }
DEMCHECK_KINDS(DEMCHECK_DECLARE_KIND)
#undef DEMCHECK_DECLARE_KIND

const std::vector<Kind>& registered() {
#define DEMCHECK_LIST_KIND(folder) folder::kind(),
  static const std::vector<Kind> all{DEMCHECK_KINDS(DEMCHECK_LIST_KIND)};
#undef DEMCHECK_LIST_KIND
  return all;
}

}  // namespace demcheck::kinds
