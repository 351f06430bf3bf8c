// SPDX-License-Identifier: MIT
// Not a test: the physical sky's environment table (AtmosphereEnvironment) at several sizes and
// path counts against a fine one (512 x 256 single scattering at 32 steps, 128 x 64 x 2048 paths
// for the higher orders): mean and max relative luminance error over a 180 x 90 grid of
// directions, and the worst relative error of the irradiance on six normals, with the time.
// Usage: penumbra_skytable_bench [sun elevation in degrees (40)]; camera 8 m up, sun azimuth 120.
#include "reference/AtmosphereEnvironment.h"
#include "reference/AtmosphereReference.h"
#include "reference/EnvironmentMap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

using namespace penumbra;

namespace {
constexpr double kPi = std::numbers::pi;
double lum(glm::dvec3 c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }
} // namespace

int main(int argc, char** argv) {
    AtmosphereParams p;
    const double elev = argc > 1 ? atof(argv[1]) : 40.0;
    const glm::dvec3 sun = directionFromElevationAzimuth(elev, 120.0);
    const double alt = 8.0;
    AtmosphereTableOptions truthO; truthO.width=512; truthO.height=256; truthO.multipleWidth=128; truthO.multipleHeight=64; truthO.samples=2048; truthO.stepsPerSegment=32; truthO.threads=2;
    auto t0 = std::chrono::steady_clock::now();
    auto truthT = atmosphereTable(p, alt, sun, truthO);
    double truthS = std::chrono::duration<double>(std::chrono::steady_clock::now()-t0).count();
    EnvironmentMap truth(truthO.width, truthO.height, *truthT);
    std::printf("truth table %.1f s\n", truthS);
    struct C { uint32_t w,h,mw,mh,s,steps; } cs[] = {
        {64,32,16,8,64,16},{128,64,32,16,128,16},{256,128,32,16,256,16},{256,128,64,32,256,16},{256,128,64,32,64,16},{512,256,64,32,256,16},{256,128,64,32,1024,16},{256,128,128,64,256,16}};
    glm::vec3 normals[] = {{0,1,0},{1,0,0},{0,0,1},{-0.7f,0.7f,0},{0.5f,0.5f,0.7f},{0,-1,0}};
    auto irr = [&](const EnvironmentMap& m, glm::vec3 n){ // quadrature on a 400x200 grid
        double e=0; const int W=400,H=200;
        for(int y=0;y<H;++y){double c0=std::cos(kPi*y/H),c1=std::cos(kPi*(y+1)/H);
          for(int x=0;x<W;++x){glm::vec3 d=EnvironmentMap::texelDirection(x,y,W,H); double c=glm::dot(d,glm::normalize(n)); if(c<=0)continue; e+=lum(glm::dvec3(m.radiance(d)))*c*2*kPi/W*(c0-c1);} }
        return e; };
    double truthIrr[6]; for(int i=0;i<6;++i) truthIrr[i]=irr(truth,normals[i]);
    for (auto c : cs) {
        AtmosphereTableOptions o; o.width=c.w;o.height=c.h;o.multipleWidth=c.mw;o.multipleHeight=c.mh;o.samples=c.s;o.stepsPerSegment=c.steps;o.threads=2;
        auto t = std::chrono::steady_clock::now();
        auto tab = atmosphereTable(p, alt, sun, o);
        double sec = std::chrono::duration<double>(std::chrono::steady_clock::now()-t).count();
        EnvironmentMap m(c.w,c.h,*tab);
        double rel=0; int n=0; double mx=0;
        for(int y=0;y<90;++y)for(int x=0;x<180;++x){ glm::vec3 d=EnvironmentMap::texelDirection(x,y,180,90);
            double a=lum(glm::dvec3(m.radiance(d))), b=lum(glm::dvec3(truth.radiance(d))); if(b<=0)continue; double r=std::abs(a-b)/b; rel+=r; mx=std::max(mx,r); ++n;}
        double ie=0; for(int i=0;i<6;++i) ie=std::max(ie, std::abs(irr(m,normals[i])-truthIrr[i])/truthIrr[i]);
        std::printf("%3ux%-3u multi %3ux%-3u x%4u steps %2u: %.2f s  sky mean rel %.4f max %.3f  irradiance max rel %.5f\n", c.w,c.h,c.mw,c.mh,c.s,c.steps,sec,rel/n,mx,ie);
    }
}
