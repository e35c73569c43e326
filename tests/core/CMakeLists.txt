# Tests of bodyfollow::core land here.
