#pragma once
// The headless workbench's scripts: one action per line, '#' starts a comment.
//   open PATH            open a recipe (starts its run, paused)
//   set KEY VALUE        as typing VALUE into KEY's field in the parameter panel and confirming:
//                        the run restarts from the stage the key shapes (edit_policy.hpp)
//   ask KEY VALUE        as typing it only: a key whose edit restarts the run opens the
//                        confirmation dialog (drawn: a screenshot shows it); a live key, or
//                        the ball before its release, is applied at once
//   confirm | cancel     "Apply" or "Cancel" in that dialog (no dialog open: the script stops);
//                        Cancel leaves the recipe, its edits and the run as they were
//   run N                grant N steps and wait for them, then draw a frame
//   finish               run to the end (an impact: until the ball is at rest or max_time)
//   step                 one step (a bed) or one sample (an impact)
//   reset                the Reset button: the run restarts, the edits applied
//   play | pause         and "frames N" draws N frames (each grants steps/frame when playing)
//   spf N                steps per frame
//   colour MODE          packing, coordination, speed, psi6, overlap, initial_x, force
//   click X Y            a left click at window pixel (X, Y) (selects a grain in the scene)
//   scroll X Y WHEEL     the mouse wheel at (X, Y): zoom the scene
//   panel NAME           parameters, bed, energy, inspect, log or sweep
//   save PATH            "save as recipe"
//   snapshot PATH        the scene view's image alone
//   screenshot PATH      the whole window (and PATH.layout.json: the windows' rectangles)
//   expect-refused TEXT  the last "set" or "ask" must have been refused (an invalid value:
//                        `crater check`'s message) with a message containing TEXT
//   record-start DIR     "Record": the scene's frames (one per UI frame showing a new state) into DIR
//   record-stop          "Stop": DIR/movie.mp4 from the frames (prints render::make_movie's message)
//   dump-readout PATH    JSON: steps, t, steps/s, particle-steps/s, released, edits, the edit
//                        waiting for its confirmation (its question), the recording,
//                        the scene's mapping, the selection and its contacts (tests read it)
//   dump-world PATH      CSV id,x,y,radius,vx,vy,omega of the state on screen (shortest round-trip digits)
//   sweep-wait N         a sweep recipe: Play, then wait until N of its points are done and the next
//                        run has started (or the sweep ended), and the figure shows the N
//                        ("finish" waits for the whole sweep)
//   dump-model PATH      a model recipe: its curves as drawn, the CSV poncelet_curves.csv holds
//   dump-log PATH        the Log tab's lines, one a line
//   tool NAME            the scene's drag: look, pull (hold a grain by a spring) or aim (the ball's launch)
//   mouse-down X Y       the left button pressed at window pixel (X, Y); mouse-move X Y moves it
//                        (held or not); mouse-up X Y lets it go there
//   scrub K              show history state K (0 the first; negative counts from the last) and pause
//   live                 back to the live run's latest state
//   branch               a new run from the state on screen (the Branch button)
// An unknown action or a failed expectation throws std::runtime_error naming the line.
#include <string>

#include "workbench/gui/panels.hpp"

namespace crater::gui {

class ScriptHost {
 public:
  virtual ~ScriptHost() = default;
  virtual Workbench& workbench() = 0;
  virtual UiState& ui() = 0;
  virtual void frame() = 0;
  virtual void click(float x, float y) = 0;
  virtual void scroll(float x, float y, float wheel) = 0;
  virtual void mouse(float x, float y, bool down) = 0;  // the pointer at (x, y), the left button down or up
  virtual void screenshot(const std::string& path) = 0;
  virtual const UiLayout& layout() const = 0;  // of the last frame
};

void run_script_file(const std::string& path, ScriptHost& host);
void run_script_line(const std::string& line, ScriptHost& host);
void write_layout(const UiLayout& layout, const std::string& path);
void write_readout(Workbench& wb, const UiState& ui, const UiLayout& layout, const std::string& path);
void write_world_csv(const sim::World& world, const std::string& path);
void write_model_csv(const runs::PonceletFigure& figure, const std::string& path);

}  // namespace crater::gui
