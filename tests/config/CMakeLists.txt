# Tests of bodyfollow::config land here.
