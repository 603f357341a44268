// Uses an installed libqmap: one photoreal Q-map must give L back.
#include <qmap/stack.h>

#include <cstdio>

int main() {
    qmap::QMapParams p;
    p.in.operator1 = p.out.operator1 = static_cast<double>(qmap::Op::BAlone);
    p.in.operator2 = p.out.operator2 = static_cast<double>(qmap::Op::AAlone);
    const qmap::Stack stack({qmap::QMap(p)});
    const qmap::ShadeInput in{{0.1, 0.2, 0.3}, {0.0, 0.0, 1.0}, {0.25, 0.5, 0.75}, {1.0, 0.0, 0.0}, 1.0};
    const qmap::Colour c = stack.shade(in);
    const bool ok = c.r == 0.25 && c.g == 0.5 && c.b == 0.75 && c.a == 1.0;
    std::printf("%s %s\n", ok ? "ok" : "FAIL", c.toString().c_str());
    return ok ? 0 : 1;
}
