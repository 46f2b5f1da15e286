#include "core/plan/batch_eligibility.hpp"

#include "core/sh/volume.hpp"
#include "core/shadows/drop_shadow.hpp"

namespace twinlight::core {

std::vector<OwnList> own_list_reasons(const Scene& scene) {
  std::vector<OwnList> out(scene.objects.size(), OwnList::kNo);
  std::vector<Bounds> proxies;
  for (const Volume& v : scene.volumes)
    proxies.push_back(transform_bounds({glm::vec3(-1.0f), glm::vec3(1.0f)}, volume_proxy_to_world(v)));
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (o.shadow_cookie) {
      out[i] = OwnList::kShadowCookie;
      continue;
    }
    const Bounds b = transform_bounds(scene.meshes[o.mesh].bounds, o.world);
    for (const Bounds& p : proxies) {
      if (glm::all(glm::lessThanEqual(b.min, p.max)) && glm::all(glm::lessThanEqual(p.min, b.max)))
        out[i] = OwnList::kAmbientVolume;
    }
  }
  // The view only moves the box's eye-space planes: the caster and receivers are the scene's.
  const DropShadowPlan drop = plan_drop_shadow(scene, glm::mat4(1.0f));
  if (drop.enabled) {
    for (int r : drop.receivers) out[size_t(r)] = OwnList::kDropShadowReceiver;
    out[size_t(drop.box.caster)] = OwnList::kDropShadowCaster;
  }
  return out;
}

}  // namespace twinlight::core
