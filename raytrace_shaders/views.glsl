// The teaching views (docs/views.md, scene/FrameView.h): what a frame shows instead of
// the picture, each compiled in only when asked (app/shader/ViewDefines):
//   VIEW_HEATMAP    the rays the pixel cost: R queue rays traced (primary, reflected,
//                   refracted), G shadow rays, B their sum, over all its samples
//   VIEW_NORMALS    the outward normal at the pixel centre's first hit (N_s: N_g but on
//                   a smooth triangle)
//   VIEW_DEPTH      the distance from the camera to that hit
//   VIEW_OBJECT_ID  1 + the hit object's number: spheres, planes, boxes, then meshes
// Each writes 0 where the ray meets nothing. The CPU reference writes the same data
// (app/reference, renderReferenceView), and app/views makes pictures of them.
//
// The tracer's code calls the hooks below where a ray is traced or an object found;
// without the view's define each hook is empty, and the shaded program is the same text.

#ifdef VIEW_HEATMAP
int view_queue_rays = 0;
int view_shadow_rays = 0;
// The shadow rays light_visibility traces for one light: its samples on a disc, one for a point.
int view_shadow_ray_count(in GpuLight light)
{
#ifdef FEATURE_SOFT_SHADOWS
    return light.position_radius.w > 0.0 ? int(light.color_samples.w) : 1;
#else
    return 1;
#endif
}
#define VIEW_COUNT_QUEUE_RAY() ++view_queue_rays
#define VIEW_COUNT_SHADOW_RAYS(light) view_shadow_rays += view_shadow_ray_count(light)
#else
#define VIEW_COUNT_QUEUE_RAY()
#define VIEW_COUNT_SHADOW_RAYS(light)
#endif

#ifdef VIEW_OBJECT_ID
int view_hit_object = -1; // the nearest object so far of the last next_intersection
#define VIEW_RECORD_OBJECT(number) view_hit_object = (number)
#else
#define VIEW_RECORD_OBJECT(number)
#endif

#if defined(VIEW_NORMALS) || defined(VIEW_DEPTH) || defined(VIEW_OBJECT_ID)
#define VIEW_OF_PRIMARY_HIT
#endif
