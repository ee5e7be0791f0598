package org.netbeans.validation.api;
public class Problems { public void append(String problem) {} public void add(Object problem) {} }
