#include "engine/core/system_context.h"

#include "engine/core/errors.h"

namespace ohprl {

SystemBinding::SystemBinding(std::string name_in, std::string type_in,
                             const Declaration& declaration, bool after_reset_in)
    : name(std::move(name_in)),
      type(std::move(type_in)),
      stream_key(stable_hash(name)),
      after_reset(after_reset_in) {
  for (DataId id : declaration.touched()) {
    if (id >= access.size()) {
      access.resize(id + 1, Access::none);
      prepare_access.resize(id + 1, Access::none);
    }
    access[id] = declaration.access(id);
    prepare_access[id] = declaration.prepare_access(id);
  }
}

void SystemContext::throw_access_error(DataId id, Access needed) const {
  const DataInfo& info = DataRegistry::instance().info(id);
  const std::string who = "system '" + binding_.name + "' (type " + binding_.type + ")";
  const std::string what = std::string(to_string(info.kind)) + " '" + info.name + "'";
  if (binding_.access_to(id, preparing()) == Access::read) {
    const bool created = binding_.access_to(id, true) == Access::write;
    throw AccessError(
        who + " writes " + what +
        (created ? ", which it creates in prepare() and may only read afterwards"
                 : ", which it declares read-only; declare it with write<" + info.name + ">()"));
  }
  throw AccessError(who + (needed == Access::write ? " writes " : " reads ") + what +
                    ", which it does not declare; add it to declare()");
}

}  // namespace ohprl
