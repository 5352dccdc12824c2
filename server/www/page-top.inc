<!--# page-top.inc - the head and the header (brand, navigation, units) of every viewer page. mk/embed.sh
     puts it in place of each page's line <!--#include page-top.inc title="..."--> with {{title}} set;
     lines that open with "<!--#" (this comment) are left out of the pages. -->
<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{{title}}</title>
<link rel="stylesheet" href="/www/style.css">
<link rel="icon" href="data:,">
</head>
<body data-state="loading">
<header>
  <a class="brand" href="/">woundtract</a>
  <nav><a href="/">Jobs</a> · <a href="/submit">Submit a case</a></nav>
  <label>Units <select id="units"><option value="si">SI</option><option value="imperial">imperial</option></select></label>
</header>
<main>
<p id="page-error" class="error" role="alert" hidden></p>
