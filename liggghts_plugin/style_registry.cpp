// Registers this project's fix styles in LIGGGHTS 3.8, which has no plugin
// command: its style table `Modify::fix_map` is a private member.
//
// Private member access via template instantiation: C++ ([temp.explicit],
// "the usual access checking rules do not apply to names used to specify
// explicit instantiations") lets an explicit instantiation name a private
// member as a template argument. PrivateMember below is instantiated once with
// &Modify::fix_map; its friend function modify_fix_map() returns that member
// pointer to the rest of this file. Nothing else in the project touches
// LIGGGHTS internals this way: this is the one place to change if LIGGGHTS
// ever grows a public registration API.
#include "style_registry.h"

#include <map>
#include <string>

#include "fix_collapse_diagnostics.h"
#include "fix_ibm_fluid.h"
#include "fix_lubrication.h"
#include "lammps.h"
#include "modify.h"

namespace gibm {
namespace {

// Same signature as the private typedef Modify::FixCreator.
using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);
using FixMapMember = std::map<std::string, FixCreator>* LAMMPS_NS::Modify::*;

FixMapMember modify_fix_map();

template <FixMapMember Member>
struct PrivateMember {
  friend FixMapMember modify_fix_map() { return Member; }
};
template struct PrivateMember<&LAMMPS_NS::Modify::fix_map>;

// The creator LIGGGHTS's own styles use (Modify::fix_creator<T>).
template <typename T>
LAMMPS_NS::Fix* create_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

}  // namespace

void register_fix_styles(LAMMPS_NS::LAMMPS* lmp) {
  std::map<std::string, FixCreator>& fix_map = *(lmp->modify->*modify_fix_map());
  fix_map["lubrication"] = &create_fix<FixLubrication>;
  fix_map["ibm/fluid"] = &create_fix<FixIbmFluid>;
  fix_map["collapse/diagnostics"] = &create_fix<FixCollapseDiagnostics>;
}

}  // namespace gibm
