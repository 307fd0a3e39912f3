// The scene's choice of contact treatment ([contact] in scene files): two options of the normal
// contact whose defaults are the model as it has always run, so a scene that names neither, or
// names their defaults, gives the same results and run ids as before.
#pragma once

#include <array>
#include <string_view>

namespace sandpile {

// When a contact begins or ends between two steps. step: the force at each step is the law at
// that step's state, so a contact's first and last force stand for a whole step it spent only
// partly in contact (a first-order error in the step, whatever the integrator). resolved: the
// force is the law averaged over the step-long window around the force evaluation, along the
// straight path of the current overlap and overlap rate: the fraction of the window in contact
// times the law at the middle of that part. Inside a contact it is the step law, bit for bit.
enum class ContactCrossing { step, resolved };

// The damping of the normal force. normal: along the normal, −γ m_eff (v_i − v_j)·n (SPEC 8.1,
// what we use). printed: −γ m_eff |v_i − v_j|, Eq. 3 and 8 as printed in the paper, which pulls
// the disks together whether they approach or separate. Even in time, it gives a binary
// collision back all its speed. The springs of Eq. 5 keep their damping along the axis either
// way: printed there too, a grain's inner vibration would keep its energy in the same way, and
// with no friction in the composite model nothing would bring a pile to rest.
enum class ContactDamping { normal, printed };

struct ContactParams {
  ContactCrossing crossing = ContactCrossing::step;
  ContactDamping damping = ContactDamping::normal;

  bool is_default() const {
    return crossing == ContactCrossing::step && damping == ContactDamping::normal;
  }
};

// The keys of [contact] and their default values: a run's identity leaves out a key set to its
// default (sweep/study/expand_runs.cpp), so that naming the default keeps the run's id.
struct ContactOptionDefault {
  std::string_view key, value;
};
inline constexpr std::string_view contact_table = "contact";
inline constexpr std::array<ContactOptionDefault, 2> contact_option_defaults{
    {{"crossing", "step"}, {"damping", "normal"}}};

// The scene's contact treatment, for the effects whose laws follow it (platform, walls), which
// read it by name as effects read each other's parameters (Config is SceneConfig).
template <class Config>
const ContactParams& contact_params_of(const Config& c) {
  return c.effect_params.template get<ContactParams>(contact_table);
}

}  // namespace sandpile
