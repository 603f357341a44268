// A pinhole camera beside a hatched wall, evaluated through libqmap
// alone: the surface-point measures of screen-stable marks (screen_gap), for
// bench/screen.sh (qmap_screen) and the unit tests (screen_test.cpp).
//
// The scene is bench/screen/scenes/screen_wall.pov: a hatched wall receding
// from the camera (WallCamera), 60 degrees across. Each pixel's footprint is the ray cone of
// pov_patch/trace-ray-cones.patch (perspective camera): the RMS over the right
// and lower neighbours of the angle between the rays, times the distance.
#pragma once

#include <qmap/qmap.h>

#include <cmath>
#include <vector>

namespace qmap::sim {

// The camera looks along z, yawed right so that the vanishing point of z
// lies on column W/6; the wall x = 1 fills the image right of it, from 0.8
// units away at the right edge to the far distance at the vanishing point
// (about 27 units 16 columns right of it at 640 pixels across). The hatch's
// lines on the wall are vertical on screen (planes z = k g): the row
// spectrum gives their spacing, and one image column is one depth.
struct WallCamera {
    int width = 64, height = 48;
    double z = 0.0, x = 0.0;  // the camera at <x, 0, z> (x < 1)
    Vec3 direction, right, up;

    WallCamera(int w, int h, double cameraZ, double cameraX = 0.0) : width(w), height(h), z(cameraZ), x(cameraX) {
        const double aspect = static_cast<double>(w) / h;
        const double tanHalfH = std::tan(30.0 * M_PI / 180.0);
        const double yaw = std::atan(2.0 * tanHalfH / 3.0);  // z's vanishing point on column W/6
        direction = Vec3(std::sin(yaw), 0.0, std::cos(yaw)) * (aspect / (2.0 * tanHalfH));
        right = Vec3(std::cos(yaw), 0.0, -std::sin(yaw)) * aspect;
        up = Vec3(0.0, 1.0, 0.0);
    }
    Vec3 origin() const { return Vec3(x, 0.0, z); }
    // The ray through pixel (px, py) (0, 0 top left), as CreateCameraRay makes it.
    Vec3 ray(double px, double py) const {
        const double x0 = (px + 0.5) / width - 0.5, y0 = 0.5 - (py + 0.5) / height;
        return direction + right * x0 + up * y0;
    }
    // The cone spread for a ray d of CreateCameraRay's scale (SetRayCone's closed form).
    double spread(const Vec3& d) const {
        const Vec3 r[2] = {right / static_cast<double>(width), up / static_cast<double>(height)};
        const double dd = d.x * d.x + d.y * d.y + d.z * d.z;
        double s2 = 0.0;
        for (const Vec3& v : r) {
            const double rd = v.x * d.x + v.y * d.y + v.z * d.z;
            s2 += (v.x * v.x + v.y * v.y + v.z * v.z - rd * rd / dd) / dd;
        }
        return std::sqrt(s2 / 2.0);
    }
    // The shading input for the wall point p seen from this camera.
    ShadeInput at(const Vec3& p) const {
        ShadeInput in;
        in.position = p;
        in.normal = Vec3(-1.0, 0.0, 0.0);
        in.light = Rgb{1.0, 1.0, 1.0};
        in.diffuse = Rgb{1.0, 1.0, 1.0};
        in.diffuseOpacity = 1.0;
        const Vec3 v = p - origin();
        const double along = v.x * direction.x + v.y * direction.y + v.z * direction.z;
        const double dd = direction.x * direction.x + direction.y * direction.y + direction.z * direction.z;
        const Vec3 d = v * (dd / along);  // the ray at CreateCameraRay's scale
        in.direction = d;
        in.footprint = spread(d) * std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        return in;
    }
    // The wall point under pixel (px, py); false where the ray misses the wall.
    bool wall(double px, double py, Vec3* p) const {
        const Vec3 d = ray(px, py);
        if (!(d.x > 0.0)) return false;
        *p = origin() + d * ((1.0 - x) / d.x);
        return true;
    }
    double vanishingColumn() const { return width / 6.0; }
};

// The share of ink that changes between frames at fixed surface points, for
// a dolly of the camera toward the wall (along x, `toward`) or along it (z):
// the points are the wall points of frame
// t's pixel centres (from `firstColumn` columns right of the vanishing point), ink is
// coverage >= 0.5 (I = 1 for every point: the tone of the Q-map's first band).
struct Swimming {
    long ink = 0;         // points that are ink in frame t or t + 1
    long changed = 0;     // of those, the points whose ink changed
    long fadingChanged = 0;  // ... where some set's octave fades between frame t and t + 1
    long fading = 0;      // ink points whose octave fades between the frames
    long clampChanged = 0;   // ... where no octave fades but some set's contrast (the frequency clamp) changes
    long clamped = 0;        // ink points, no octave fading, whose contrast changes between the frames
    double share() const { return ink ? static_cast<double>(changed - fadingChanged - clampChanged) / ink : 0.0; }
    double shareAll() const { return ink ? static_cast<double>(changed) / ink : 0.0; }
};

// What changes at the point between two frames besides the lines themselves,
// from each set's octave in both frames (QMap::screenOctaves, once a frame):
//   fading:   some set's lambda (octave + phase) passes through a fade window
//             [o + kScreenFadeStart, o + kScreenFadeEnd] on the way from frame t's
//             footprint to frame t + 1's (a frame's step can cross a whole window);
//   contrast: some set's contrast (the frequency clamp of screen_foreshortening,
//             qmap/screen.h) differs: its lines are becoming their tone, or coming
//             out of it. The sets' own gaps stand for their adapted ones (the first
//             band of a Q-map without gap bands).
struct Windows {
    bool fading = false, contrast = false;
};

inline Windows windowsBetween(const QMap& m, const ShadeInput& a, const ShadeInput& b) {
    Windows w;
    ScreenOctave oa[3], ob[3];
    if (!m.screenOctaves(a, oa) || !m.screenOctaves(b, ob)) return w;
    const QMapParams& p = m.params();
    const int sets = p.slabSets.empty() ? 3 : static_cast<int>(p.slabSets.size());
    for (int s = 0; s < sets; ++s) {
        const double la = oa[s].octave + oa[s].phase, lb = ob[s].octave + ob[s].phase;
        const double lo = std::fmin(la, lb), hi = std::fmax(la, lb);
        w.fading = w.fading || std::floor(hi - kScreenFadeStart) >= std::ceil(lo - kScreenFadeEnd);
        const double g = !p.slabSets.empty() && p.slabSets[s].gap ? *p.slabSets[s].gap : p.gap.value;
        w.contrast = w.contrast || oa[s].contrast(g) != ob[s].contrast(g);
    }
    return w;
}

inline Swimming swimming(const QMap& m, int width, int height, int frames, double step, double firstColumn,
                         bool toward = true) {
    Swimming r;
    for (int t = 0; t + 1 < frames; ++t) {
        const WallCamera a(width, height, toward ? 0.0 : step * t, toward ? step * t : 0.0);
        const WallCamera b(width, height, toward ? 0.0 : step * (t + 1), toward ? step * (t + 1) : 0.0);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                Vec3 p;
                if (x + 0.5 - a.vanishingColumn() < firstColumn) continue;
                if (!a.wall(x, y, &p) || !(p.z > b.z + 0.5 * (1.0 - b.x))) continue;  // well in front of the next camera
                const ShadeInput ia = a.at(p), ib = b.at(p);
                const bool inkA = m.coverage(ia, 1.0) >= 0.5, inkB = m.coverage(ib, 1.0) >= 0.5;
                if (!inkA && !inkB) continue;
                const Windows w = windowsBetween(m, ia, ib);
                const bool fade = w.fading, clamp = !fade && w.contrast;
                ++r.ink;
                r.fading += fade;
                r.clamped += clamp;
                if (inkA != inkB) {
                    ++r.changed;
                    r.fadingChanged += fade;
                    r.clampChanged += clamp;
                }
            }
        }
    }
    return r;
}

}  // namespace qmap::sim
