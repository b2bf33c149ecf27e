"""ROS 2 on the offshore island: the ROS 2 face (fathom's state as ROS 2 topics), the ROS 2 arm
backend (drive an arm that sits behind ros2_control) and the MuJoCo arm as a ROS 2 node."""
