# Tests of bodyfollow::kinematics land here.
