#pragma once
// A scene being simulated for the viewer and `slipsim render`, advanced one tick at a time:
// - experiment scenes run their Experiment, one control tick per Step;
// - slip scenes (the paper's free slip) run as an experiment of the free_slip controller (the
//   grasp procedure, then nothing stops the object), so the viewer can swap a stopper in;
// - other scenes (arm, gripper, objects) step their physics, one world step per Step.

#include <memory>
#include <string>

#include "engine/core/controller_params.h"
#include "engine/render/camera.h"
#include "engine/render/world_render_adapter.h"
#include "engine/scenario/experiment.h"
#include "engine/scenario/scene_config.h"
#include "engine/scenario/scene_run.h"

namespace slip {

class ScenePlayer {
 public:
  /// Builds the scene (throws ConfigError on a bad scene or controller).
  explicit ScenePlayer(const SceneConfig& scene);
  ~ScenePlayer();

  /// Starts the episode again (same seed), with the current controller and target.
  void Reset();
  /// Restarts with another controller (registry name) and parameters, keeping the target.
  void SetController(const std::string& name, const ControllerParams& params);
  /// Swaps the controller between two ticks without a restart (Experiment::SwapController); a
  /// later Reset keeps it.
  void SwapControllerLive(const std::string& name, const ControllerParams& params);
  /// Restarts with another goal angle [rad] (offered to the controller as target_deg).
  void SetTarget(double target);
  /// One tick; false once the episode is over (then it does nothing).
  bool Step();

  double time() const;                    // [s] episode time
  double tick() const { return tick_; }   // [s] simulated per Step
  double duration() const;                // [s] planned episode length
  bool finished() const;
  /// Bumped whenever the world is rebuilt (Reset, SetController): adapters must be made again.
  int generation() const { return generation_; }

  const SceneConfig& scene() const { return scene_; }
  /// A slip scene played as an experiment whose controller never stops the object.
  bool free_slip() const { return free_slip_; }
  const World& world() const;
  /// The experiment (nullptr for a plain physics scene).
  Experiment* experiment() { return experiment_.get(); }
  const Experiment* experiment() const { return experiment_.get(); }
  const ExperimentConfig* experiment_config() const { return experiment_ ? &experiment_config_ : nullptr; }

  /// Draw items of this world (the rig's kinematic arm included); rebuild after generation() changes.
  std::unique_ptr<WorldRenderAdapter> MakeAdapter(Renderer& renderer) const;
  /// The world body of the held object (-1 for plain scenes without objects).
  int object_body() const;
  /// A framing of the scene: for the rig "grasp", "side" or "overview"; plain scenes frame their bounds.
  OrbitCamera Camera(const std::string& framing) const;

 private:
  void Build();

  SceneConfig scene_;
  ExperimentConfig experiment_config_;
  std::unique_ptr<Experiment> experiment_;
  std::unique_ptr<SceneRun> run_;
  double tick_ = 0.001;
  int generation_ = 0;
  bool free_slip_ = false;
};

/// A slip scene as the experiment the viewer runs: the same rig, object, opening and slope, the
/// grasp procedure of the controllers and no stop.
SceneConfig SlipSceneAsExperiment(const SceneConfig& slip_scene);

}  // namespace slip
