package edu.umd.cs.findbugs.annotations;
import java.lang.annotation.*;
@Retention(RetentionPolicy.CLASS)
public @interface CheckForNull {}
