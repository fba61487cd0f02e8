#include "sim/crosscheck/box2d_settling.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace crater::sim::crosscheck {

namespace {

constexpr std::uintptr_t kBallTag = 1;

// Crater's friction law per pair instead of Box2D's sqrt(μ1 μ2) mixing: PreSolve
// runs before every solve of a touching contact.
class FrictionLaw : public b2ContactListener {
 public:
  FrictionLaw(float mu_grain, float mu_ball) : mu_grain_(mu_grain), mu_ball_(mu_ball) {}
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    const bool ball = contact->GetFixtureA()->GetUserData().pointer == kBallTag ||
                      contact->GetFixtureB()->GetUserData().pointer == kBallTag;
    contact->SetFriction(ball ? mu_ball_ : mu_grain_);
    contact->SetRestitution(0.0f);
    if (ball) touched_ball = true;
  }
  bool touched_ball = false;

 private:
  float mu_grain_, mu_ball_;
};

float f(double x) { return static_cast<float>(x); }

b2Body* add_circle(b2World& world, b2BodyType type, double x, double y, double r, double mass, float friction,
                   std::uintptr_t tag) {
  b2BodyDef def;
  def.type = type;
  def.position.Set(f(x), f(y));
  def.angle = 0.0f;
  b2Body* body = world.CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = f(r);
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = type == b2_dynamicBody ? f(mass / (std::numbers::pi * r * r)) : 0.0f;
  fixture.friction = friction;
  fixture.restitution = 0.0f;
  fixture.userData.pointer = tag;
  body->CreateFixture(&fixture);
  return body;
}

void add_wall(b2World& world, double x, double y0, double y1) {
  b2BodyDef def;
  b2Body* body = world.CreateBody(&def);
  b2EdgeShape edge;
  edge.SetTwoSided(b2Vec2(f(x), f(y0)), b2Vec2(f(x), f(y1)));
  body->CreateFixture(&edge, 0.0f);
}

}  // namespace

Box2dResult run_box2d_settling(const Particles& p, const Box& box, const Box2dDrop& drop,
                               const ImpactControl& control, const Box2dSettings& settings,
                               const Box2dObserver& observer) {
  const auto start = std::chrono::steady_clock::now();
  if (!(settings.steps_per_time > 0.0) || settings.velocity_iterations < 1 || settings.position_iterations < 0)
    throw std::invalid_argument("box2d: steps_per_time must be > 0, velocity_iterations >= 1");
  const BallPlacement& ball = drop.ball;
  // Box2D's origin at the ball's release centre (float32 keeps the ball's coordinates small).
  const double ox = ball.x, oy = ball.y;
  const double x_lo = box.x_min, x_hi = box.x_min + box.width, w = box.width;

  b2World world(b2Vec2(0.0f, f(-drop.gravity)));
  world.SetAllowSleeping(settings.allow_sleep);
  FrictionLaw law(f(drop.mu_grain), f(drop.mu_ball));
  world.SetContactListener(&law);

  Box2dResult out;
  double top = -HUGE_VAL, bottom = HUGE_VAL;
  const auto relative_x = [&](double x) { return box.periodic_x ? box.wrap_x(x) - ox : x - ox; };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Kind k = p.kind[i];
    if (k == Kind::Projectile || k == Kind::Wall)
      throw std::invalid_argument("box2d: the bed holds a ball or wall grains; strike a bed without them");
    const bool fixed = k == Kind::Fixed;
    const double x = relative_x(p.x[i]), y = p.y[i] - oy, r = p.radius[i];
    add_circle(world, fixed ? b2_staticBody : b2_dynamicBody, x, y, r, p.mass[i], f(drop.mu_grain), 0);
    ++(fixed ? out.static_bodies : out.dynamic_bodies);
    top = std::max(top, y + r);
    bottom = std::min(bottom, y - r);
    // The periodic images of the grains near either side, static.
    if (box.periodic_x) {
      const double xa = box.wrap_x(p.x[i]);
      if (xa - x_lo < settings.edge_copy_width) {
        add_circle(world, b2_staticBody, x + w, y, r, p.mass[i], f(drop.mu_grain), 0);
        ++out.static_bodies;
      }
      if (x_hi - xa < settings.edge_copy_width) {
        add_circle(world, b2_staticBody, x - w, y, r, p.mass[i], f(drop.mu_grain), 0);
        ++out.static_bodies;
      }
    }
  }
  const double reach = box.periodic_x ? settings.edge_copy_width + 1.0 : 0.0;
  const double height = top - bottom;
  add_wall(world, x_lo - reach - ox, bottom, top + 2.0 * height + 100.0);
  add_wall(world, x_hi + reach - ox, bottom, top + 2.0 * height + 100.0);

  const double R = ball.radius;
  const double m_b = ball.density * std::numbers::pi * R * R;
  b2Body* b = add_circle(world, b2_dynamicBody, 0.0, 0.0, R, m_b, f(drop.mu_ball), kBallTag);
  b->SetLinearVelocity(b2Vec2(f(ball.vx), f(ball.vy)));
  b->SetBullet(false);
  ++out.dynamic_bodies;

  const float h = f(1.0 / settings.steps_per_time);
  const auto steps_per_sample = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(control.sample_interval * settings.steps_per_time)));
  const auto window = static_cast<std::size_t>(std::ceil(control.rest_time / control.sample_interval));
  std::vector<double> ball_y, ball_speed;
  double t = 0.0;
  auto record = [&] {
    const b2Vec2 pos = b->GetPosition();
    const b2Vec2 v = b->GetLinearVelocity();
    const double s = -static_cast<double>(pos.y), s_dot = -static_cast<double>(v.y);
    double s_ddot = NAN;
    if (!out.track.empty()) s_ddot = (s_dot - out.track.back().s_dot) / (t - out.track.back().t);
    out.track.push_back({t, s, s_dot, s_ddot});
    ball_y.push_back(pos.y);
    ball_speed.push_back(std::hypot(static_cast<double>(v.x), static_cast<double>(v.y)));
  };
  record();
  std::uint64_t n = 0;
  while (t < control.max_time) {
    for (std::uint64_t k = 0; k < steps_per_sample; ++k) {
      world.Step(h, settings.velocity_iterations, settings.position_iterations);
      ++n;
      if (law.touched_ball && out.first_contact_time < 0.0)
        out.first_contact_time = static_cast<double>(n) * static_cast<double>(h);
    }
    t = static_cast<double>(n) * static_cast<double>(h);
    record();
    const std::size_t rows = ball_y.size();
    if (rows > window) {
      const double fastest =
          *std::max_element(ball_speed.end() - static_cast<std::ptrdiff_t>(window), ball_speed.end());
      const double crept = std::fabs(ball_y.back() - ball_y[rows - 1 - window]);
      if (fastest < control.rest_speed && crept < control.creep_distance) {
        out.at_rest = true;
        break;
      }
    }
    if (observer && !observer(t, out.track.back().s, out.track.back().s_dot)) {
      out.interrupted = true;
      break;
    }
  }
  out.duration = t;
  out.steps = n;
  out.depth = out.track.back().s;
  out.stopping_time = stopping_time(out.track, control.rest_speed);
  out.final_angle = b->GetAngle();
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace crater::sim::crosscheck
