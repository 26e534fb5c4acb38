// Planar geometry for the simulator: vectors, poses, ray–shape tests.
#pragma once

#include <cmath>

namespace swarmhh::sim {

struct Vec2 {
    float x = 0.0f;
    float y = 0.0f;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(float s, Vec2 a) { return {s * a.x, s * a.y}; }
inline float dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline float cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline float length(Vec2 a) { return std::sqrt(dot(a, a)); }
inline float length_sq(Vec2 a) { return dot(a, a); }
inline Vec2 unit_from_angle(float rad) { return {std::cos(rad), std::sin(rad)}; }
// Rotate a body-frame vector into the world frame by `heading_rad`.
inline Vec2 rotate(Vec2 v, float heading_rad)
{
    const float c = std::cos(heading_rad), s = std::sin(heading_rad);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

struct Pose {
    Vec2 p;
    float heading_rad = 0.0f;  // CCW from +x, (-pi, pi]
};

inline float wrap_angle(float a)
{
    constexpr float kPi = 3.14159265358979f;
    a = std::fmod(a, 2.0f * kPi);
    if (a <= -kPi) a += 2.0f * kPi;
    if (a > kPi) a -= 2.0f * kPi;
    return a;
}

// Distance along the ray origin + t·dir (|dir| = 1, t in [0, max_t]) to a
// circle; returns max_t if the ray misses or starts inside.
inline float ray_circle(Vec2 origin, Vec2 dir, Vec2 centre, float radius, float max_t)
{
    const Vec2 m = origin - centre;
    const float b = dot(m, dir);
    const float c = dot(m, m) - radius * radius;
    if (c <= 0.0f) return 0.0f;          // origin inside: touching
    if (b > 0.0f) return max_t;          // pointing away
    const float disc = b * b - c;
    if (disc < 0.0f) return max_t;
    const float t = -b - std::sqrt(disc);
    return (t >= 0.0f && t < max_t) ? t : max_t;
}

// Distance along the ray to the inside of the axis-aligned box [0,w]×[0,h]
// (the arena walls), the ray starting inside it.
inline float ray_box_inside(Vec2 origin, Vec2 dir, float w, float h, float max_t)
{
    float t = max_t;
    if (dir.x > 0.0f) t = std::fmin(t, (w - origin.x) / dir.x);
    if (dir.x < 0.0f) t = std::fmin(t, -origin.x / dir.x);
    if (dir.y > 0.0f) t = std::fmin(t, (h - origin.y) / dir.y);
    if (dir.y < 0.0f) t = std::fmin(t, -origin.y / dir.y);
    return t < 0.0f ? 0.0f : t;
}

}  // namespace swarmhh::sim
