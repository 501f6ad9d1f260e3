#pragma once
// Assembles one GLSL stage as: `#version 330 core`, one `#define` per enabled feature, the shared
// chunks in order, the stage file (after Magnum). A scene's features become #defines,
// never runtime branches; what a scene does not use is not compiled. Features are an enum, so a
// misspelt one does not compile (and a test checks that every feature set is read by a stage of
// its program). The composer remembers where each part starts so a compiler message can be traced
// to its file and line (Mesa ignores the source-string number of `#line`, so one global numbering
// is used). GL-free, tested without a context.

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace cornrow::shaders {

// Every feature a stage can be compiled with, and its #define. One list, so the enum and the
// names cannot disagree.
#define CORNROW_SHADER_FEATURES(X)                                                                  \
    X(Bricked, "BRICKED")                   /* each brick its own texture, a part of the box */     \
    X(CompositeDvr, "COMPOSITE_DVR")        /* front-to-back emission-absorption */                 \
    X(CompositeMip, "COMPOSITE_MIP")        /* maximum intensity */                                 \
    X(CompositeIso, "COMPOSITE_ISO")        /* the first isosurface crossing */                     \
    X(CountSamples, "COUNT_SAMPLES")        /* the ray caster counts its samples */                 \
    X(EntryFromProxy, "ENTRY_FROM_PROXY")   /* rays start and end at the visible bricks' faces */   \
    X(Farthest, "FARTHEST")                 /* saturation also where the planes passed the bricks */\
    X(FilterExact, "FILTER_EXACT")          /* the scalar interpolated with float weights */        \
    X(GradientOnTheFly, "GRADIENT_ONTHEFLY")/* central differences of the scalar texture */         \
    X(GradientRgb8, "GRADIENT_RGB8")        /* gradients from an 8-bit texture */                   \
    X(GradientRgb16F, "GRADIENT_RGB16F")    /* gradients from a half-float texture */               \
    X(GradientOpacity, "GRADIENT_OPACITY")  /* opacity times the gradient magnitude (Levoy) */       \
    X(Intermediate, "INTERMEDIATE")         /* axis2d: blends the two layers around a plane */      \
    X(Jitter, "JITTER")                     /* a per-pixel offset of the first sample */            \
    X(LabelsSurface, "LABELS_SURFACE")      /* a label layer's shown regions as lit surfaces */     \
    X(LabelsTint, "LABELS_TINT")            /* a label layer colours the intensity by region */     \
    X(LabelsMask, "LABELS_MASK")            /* the intensity only within the shown regions */       \
    X(KnownLength, "KNOWN_LENGTH")          /* a slice polygon away from the clip box's faces */    \
    X(Lighting, "LIGHTING")                 /* Blinn-Phong */                                       \
    X(OpacityCorrection, "OPACITY_CORRECTION")                                                      \
    X(Ortho, "ORTHO")                       /* every ray parallel */                                \
    X(Overlays, "OVERLAYS")                 /* with a value: the overlays combined per sample */    \
    X(OverlayOps, "OVERLAY_OPS")            /* with a value: their operators, a digit each */       \
    X(Preclassified, "PRECLASSIFIED")       /* a table classified for one sample distance */        \
    X(Preintegrated, "PREINTEGRATED")       /* segments from the pre-integration table */           \
    X(ShowGradients, "SHOW_GRADIENTS")      /* colour by the gradient's direction */                \
    X(Source3D, "SOURCE_3D")                /* the slicers sample the 3D texture */                 \
    X(SourceStacks, "SOURCE_STACKS")        /* axis2d: a stack of 2D layers */                      \
    X(StackAxis, "STACK_AXIS")              /* with a value: the stack's axis, 0, 1 or 2 */         \
    X(TransferFunction2D, "TF2D")           /* with a value: a 2D function's boxes (value, |gradient|) */

enum class Feature {
#define CORNROW_FEATURE_ENUM(name, define) name,
    CORNROW_SHADER_FEATURES(CORNROW_FEATURE_ENUM)
#undef CORNROW_FEATURE_ENUM
};

inline constexpr std::array kAllFeatures{
#define CORNROW_FEATURE_LIST(name, define) Feature::name,
    CORNROW_SHADER_FEATURES(CORNROW_FEATURE_LIST)
#undef CORNROW_FEATURE_LIST
};

// The #define's name ("LIGHTING").
std::string_view defineName(Feature feature);

// A set of features, some with a value. Ordered, so equal sets give equal keys.
class Features {
public:
    Features& enable(Feature feature) { return enable(feature, ""); }
    Features& enable(Feature feature, int value) { return enable(feature, std::to_string(value)); }
    bool has(Feature feature) const { return defines_.contains(feature); }
    const std::map<Feature, std::string>& defines() const { return defines_; }
    std::string key() const;

private:
    Features& enable(Feature feature, std::string value);
    std::map<Feature, std::string> defines_;
};

struct ShaderPart {
    std::string name;
    int firstLine;  // 1-based line of the composed text where this part begins
};

struct ComposedShader {
    std::string text;
    std::vector<ShaderPart> parts;  // in order
    // Rewrites "0:LINE(COL)" (Mesa) and "0(LINE)" (NVIDIA) references in a compiler log into
    // "FILE:LINE(COL)", LINE counted within that file.
    std::string annotateLog(const std::string& log) const;
};

// Where the files a program names come from: shaders/ by default; a front end with shaders of its
// own (the bench) passes its lookup, which may fall back to this one.
using SourceLookup = std::string_view (*)(std::string_view name);

// `chunks` and `stage` are names of embedded files.
ComposedShader compose(std::string_view stage, const std::vector<std::string>& chunks, const Features& features,
                       SourceLookup sources);

}  // namespace cornrow::shaders
