#include <cstdio>

#include <sg/math/euler.hpp>
#include <sg/scene/transform_tree.hpp>

int main() {
    sg::TransformTree tree;
    sg::Transform car = tree.create("SimpleCar");
    sg::Transform wheel = tree.create("Wheel1", car);
    car.setLocalPosition({0.0f, 0.0f, 5.0f});
    car.setLocalRotation(sg::unityEulerToQuat(glm::vec3(0.0f, 90.0f, 0.0f)));  // degrees
    wheel.setLocalPosition({-1.0f, -0.5f, -1.0f});
    tree.update();  // all world matrices in one pass; reads before it are right, only slower

    glm::mat4 world = tree.find("SimpleCar/Wheel1").localToWorldMatrix();         // column-major
    std::printf("Wheel1 at (%g, %g, %g)\n", world[3].x, world[3].y, world[3].z);  // (-1, -0.5, 6)
}
