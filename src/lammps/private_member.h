// Read-only access to a private member of a LAMMPS class whose header
// Debian's LAMMPS ships or tools/install-deps.sh copies: a pointer to the
// member named in an explicit template instantiation, where C++ does not
// check access ([temp.spec]: the usual access checking rules do not apply to
// names used to specify explicit instantiations). Nothing of LAMMPS is
// changed; each use names the class and member it reads. Use the macro at
// global scope, after `using namespace LAMMPS_NS`:
//
//   FRICTION_PRIVATE_MEMBER(RegionAxis, Region, double[3], axis)
//   const double* a = region->*get(friction_private::RegionAxis());
#pragma once

namespace friction_private {
template <class C, class T>
using MemberPtr = T C::*;
template <class Tag, typename Tag::type M>
struct Rob {
  friend typename Tag::type get(Tag) { return M; }
};
}  // namespace friction_private

#define FRICTION_PRIVATE_MEMBER(Tag, Class, Type, Member) \
  namespace friction_private {                           \
  struct Tag {                                           \
    using type = MemberPtr<Class, Type>;                 \
    friend type get(Tag);                                \
  };                                                     \
  template struct Rob<Tag, &Class::Member>;              \
  }
