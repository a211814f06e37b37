# The goal (the paper's plant) as one camera frame shows it: the C++ snake_ddqn::GoalDetection of a detector
# with the header of the frame (goal_detector_node, topic snake/goal_detection): one message per colour image
# that met a depth image of the same stamp. REP 103 units.
std_msgs/Header header    # the colour image's: stamp of the frame, frame_id its optical frame
bool visible              # false: no goal found; bearing and range are then NaN, box empty, confidence 0
float64 bearing           # [rad] from the camera's optical centre to the goal, in the head frame's horizontal
                          # plane (x forward, y left), positive to the left: beta's convention (Eq. 8)
float64 range             # [m] horizontal distance from the optical centre to the plant's axis; NaN when
                          # unknown (no finite depth on the goal's pixels)
sensor_msgs/RegionOfInterest box  # the goal's pixels [px]: x_offset, y_offset of the top-left one, width, height
float64 confidence        # [0, 1] the detector's
