# Float RGBA images: PNG and TIFF files, the metrics that compare them, orientation letters.
add_library(cornrow_image STATIC image.cpp image_io.cpp image_labels.cpp image_metrics.cpp tiff_errors.cpp)
target_link_libraries(cornrow_image PUBLIC cornrow_volume PRIVATE TIFF::TIFF PNG::PNG)
